#pragma once

// A plain traversal of one file's AST for the features that look for occurrences (code
// actions, inlay hints): every statement, formula and set expression, top-level item by
// item. Visitors override the hooks they need.

#include "yagi/ast/ast.hpp"

namespace yagi::lsp {

class AstVisitor {
 public:
  virtual ~AstVisitor() = default;
  /// Before the item's contents; `index` is its position in the file.
  virtual void item(const ast::Item&, size_t /*index*/) {}
  virtual void statement(const ast::Statement&) {}
  virtual void formula(const ast::Formula&) {}
  /// Every set expression, the operands of unions and differences included.
  virtual void set(const ast::SetExpr&) {}

  void walk(const ast::File& file);
  void walk_item(const ast::Item& item);
  void walk_block(const ast::Block& block);
  void walk_statement(const ast::Statement& statement);
  void walk_formula(const ast::Formula* formula);
  void walk_set(const ast::SetExpr* set);
  void walk_operand(const ast::Operand& operand);
};

}  // namespace yagi::lsp
