#pragma once

// The semantic model of a program: symbol tables for relations, callables and events, and
// every name and variable occurrence resolved to its declaration. The checker reports from
// it; the linter and the language server (definition, references, rename, hover) use exactly
// this resolution.

#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "yagi/ast/ast.hpp"
#include "yagi/diagnostics/diagnostic.hpp"
#include "yagi/frontend/program.hpp"

namespace yagi::sema {

/// What a name or variable occurrence refers to.
enum class SymbolKind {
  kFluent,
  kFact,
  kAction,
  kProcedure,
  kEvent,
  kParameter,  // of an action, procedure or event
  kExternal,   // external variable of a setting action
  kLocal,      // assigned in a body (`$x = ...;`), first assignment declares
  kGlobal,     // assigned at top level
  kBinder,     // bound by a pattern of exists/all/pick/foreach (or a membership test)
};

bool is_variable_kind(SymbolKind kind);

struct Symbol {
  SymbolKind kind;
  std::string name;         // without `$` for variables
  ast::NodeId declaration;  // the declaring node (declaration, or first binding occurrence)
  SourceRange range;        // the declaring name's range
  ast::NodeId scope_owner = ast::kNoNode;  // for variables: the declaration or statement owning it
};

using SymbolId = uint32_t;

class SemanticModel {
 public:
  const ast::RelationDecl* relation(std::string_view name) const;
  const ast::ActionDecl* action(std::string_view name) const;
  const ast::ProcDecl* procedure(std::string_view name) const;
  const ast::EventDecl* event(std::string_view name) const;

  const std::vector<Symbol>& symbols() const { return symbols_; }
  const Symbol& symbol(SymbolId id) const { return symbols_.at(id); }

  /// The symbol an occurrence (a Name, Variable or Atom node id) refers to, if resolved.
  const Symbol* resolve(ast::NodeId occurrence) const;
  /// Every occurrence resolved to `symbol`, declaration included, in document order.
  std::vector<ast::NodeId> occurrences(SymbolId symbol) const;
  /// The range of an occurrence node.
  const SourceRange* occurrence_range(ast::NodeId occurrence) const;

  // Building (used by analyze()).
  SymbolId add_symbol(Symbol symbol);
  void add_occurrence(ast::NodeId occurrence, SourceRange range, SymbolId symbol);
  void set_relation(const std::string& name, const ast::RelationDecl* decl);
  void set_action(const std::string& name, const ast::ActionDecl* decl);
  void set_procedure(const std::string& name, const ast::ProcDecl* decl);
  void set_event(const std::string& name, const ast::EventDecl* decl);

 private:
  std::unordered_map<std::string, const ast::RelationDecl*> relations_;
  std::unordered_map<std::string, const ast::ActionDecl*> actions_;
  std::unordered_map<std::string, const ast::ProcDecl*> procedures_;
  std::unordered_map<std::string, const ast::EventDecl*> events_;
  std::vector<Symbol> symbols_;
  struct Occurrence {
    SourceRange range;
    SymbolId symbol;
  };
  std::unordered_map<ast::NodeId, Occurrence> occurrences_;
  std::vector<std::vector<ast::NodeId>> by_symbol_;  // occurrences per symbol
};

/// Resolves every name of `program` and runs the checks of spec sections 2-8, appending
/// diagnostics to `out`.
SemanticModel analyze(const frontend::Program& program, DiagnosticList& out);

}  // namespace yagi::sema
