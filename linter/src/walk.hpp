#pragma once

// One traversal of a program's AST that every rule shares: it visits statements, formulas,
// relation reads, tuples (with the role they play and the relation they belong to) and value
// expressions, and tells each visit where it stands (which declaration, which section,
// inside which `search`). Rules override only the hooks they need.

#include "yagi/ast/ast.hpp"
#include "yagi/frontend/program.hpp"
#include "yagi/sema/model.hpp"

namespace yagi::lint {

enum class Section { kTopLevel, kPrecondition, kEffect, kSignal, kProcedure, kEvent };

struct Place {
  Section section = Section::kTopLevel;
  const ast::ActionDecl* action = nullptr;
  const ast::ProcDecl* procedure = nullptr;
  const ast::EventDecl* event = nullptr;
  /// The innermost `search` lexically around the visited node, if any.
  const ast::Statement* search = nullptr;
  /// The id of the enclosing declaration (kNoNode at top level): a variable's scope owner.
  ast::NodeId owner() const;
};

/// kAdded: a tuple assigned into a relation (`F = ...`, `F += ...`, the left of a
/// difference); kRemoved: removed from it (`F -= ...`, the right of a difference); kPattern:
/// matched against a set (membership, exists, all, pick, foreach); kOther: any other set
/// literal (an operand of a comparison, a pattern's source).
enum class TupleRole { kAdded, kRemoved, kPattern, kOther };

class Visitor {
 public:
  virtual ~Visitor() = default;
  /// `parent` is the block holding the statement, nullptr for a top-level statement.
  virtual void statement(const ast::Statement&, const ast::Block*, const Place&) {}
  virtual void formula(const ast::Formula&, const Place&) {}
  /// A relation named where its contents are read: a set expression or a query `F;`.
  virtual void relation_read(const ast::Name&, const Place&) {}
  /// `relation` is the assigned relation (kAdded, kRemoved) or the pattern's source when it is
  /// a plain relation (kPattern); nullptr when unknown or undeclared.
  virtual void tuple(const ast::Tuple&, TupleRole, const ast::RelationDecl*, const Place&) {}
  /// Call arguments, `$x = value`, signals and value operands of comparisons.
  virtual void value(const ast::ValueExpr&, const Place&) {}
};

/// Visits every top-level item in execution order (each file once).
void walk_program(const frontend::Program& program, const sema::SemanticModel& model,
                  Visitor& visitor);

}  // namespace yagi::lint
