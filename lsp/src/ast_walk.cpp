#include "ast_walk.hpp"

namespace yagi::lsp {

void AstVisitor::walk(const ast::File& file) {
  for (size_t i = 0; i < file.items.size(); ++i) {
    item(file.items[i], i);
    walk_item(file.items[i]);
  }
}

void AstVisitor::walk_item(const ast::Item& item) {
  if (const auto* a = std::get_if<ast::ActionDecl>(&item.node)) {
    walk_formula(a->precondition.get());
    if (a->effect) walk_block(*a->effect);
  } else if (const auto* p = std::get_if<ast::ProcDecl>(&item.node)) {
    walk_block(p->body);
  } else if (const auto* e = std::get_if<ast::EventDecl>(&item.node)) {
    walk_block(e->body);
  } else if (const auto* s = std::get_if<ast::SenseDecl>(&item.node)) {
    walk_formula(s->condition.get());
  } else if (const auto* st = std::get_if<ast::Statement>(&item.node)) {
    walk_statement(*st);
  }
}

void AstVisitor::walk_block(const ast::Block& block) {
  for (const ast::Statement& s : block.statements) walk_statement(s);
}

void AstVisitor::walk_statement(const ast::Statement& s) {
  statement(s);
  walk_set(s.set_value.get());
  walk_formula(s.condition.get());
  walk_set(s.source.get());
  walk_block(s.body);
  if (s.else_body) walk_block(*s.else_body);
  for (const ast::Block& b : s.branches) walk_block(b);
}

void AstVisitor::walk_formula(const ast::Formula* f) {
  if (f == nullptr) return;
  formula(*f);
  walk_set(f->source.get());
  walk_operand(f->lhs);
  walk_operand(f->rhs);
  walk_formula(f->left.get());
  walk_formula(f->right.get());
}

void AstVisitor::walk_set(const ast::SetExpr* s) {
  if (s == nullptr) return;
  set(*s);
  walk_set(s->left.get());
  walk_set(s->right.get());
}

void AstVisitor::walk_operand(const ast::Operand& operand) { walk_set(operand.set.get()); }

}  // namespace yagi::lsp
