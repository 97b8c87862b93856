#include "tuple_context.hpp"

namespace yagi::lsp {
namespace {

class Finder {
 public:
  explicit Finder(uint32_t offset) : offset_(offset) {}

  std::optional<TupleColumn> found;

  void tuple(const ast::Tuple& t, const ast::Name& relation) {
    const ByteRange r = t.range.bytes;
    if (!(r.begin < offset_ && offset_ < r.end)) return;
    TupleColumn c{&t, &relation, 0, nullptr};
    for (const ast::Atom& e : t.elements) {
      if (e.range.bytes.end < offset_) ++c.column;
      if (e.range.bytes.begin < offset_ && offset_ < e.range.bytes.end) c.element = &e;
    }
    if (c.element != nullptr) {
      c.column = static_cast<size_t>(c.element - t.elements.data());
    }
    found = c;
  }

  void set(const ast::SetExpr* s, const ast::Name& relation) {
    if (s == nullptr) return;
    for (const ast::Tuple& t : s->tuples) tuple(t, relation);
    set(s->left.get(), relation);
    set(s->right.get(), relation);
  }

  void pattern(const ast::Tuple& t, const ast::SetExpr* source) {
    if (source != nullptr && source->kind == ast::SetExpr::Kind::kRelation) {
      tuple(t, source->relation);
    }
  }

  void formula(const ast::Formula* f) {
    if (f == nullptr) return;
    pattern(f->pattern, f->source.get());
    formula(f->left.get());
    formula(f->right.get());
  }

  void block(const ast::Block& b) {
    for (const ast::Statement& s : b.statements) statement(s);
  }

  void statement(const ast::Statement& s) {
    if (s.kind == ast::Statement::Kind::kFluentAssign) set(s.set_value.get(), s.name);
    formula(s.condition.get());
    if (s.kind == ast::Statement::Kind::kForeach || s.kind == ast::Statement::Kind::kPick) {
      pattern(s.pattern, s.source.get());
    }
    block(s.body);
    if (s.else_body) block(*s.else_body);
    for (const ast::Block& b : s.branches) block(b);
  }

  void item(const ast::Item& i) {
    if (const auto* a = std::get_if<ast::ActionDecl>(&i.node)) {
      formula(a->precondition.get());
      if (a->effect) block(*a->effect);
    } else if (const auto* p = std::get_if<ast::ProcDecl>(&i.node)) {
      block(p->body);
    } else if (const auto* e = std::get_if<ast::EventDecl>(&i.node)) {
      block(e->body);
    } else if (const auto* s = std::get_if<ast::Statement>(&i.node)) {
      statement(*s);
    }
  }

 private:
  uint32_t offset_;
};

}  // namespace

std::optional<TupleColumn> tuple_column_at(const Analysis& analysis, uint32_t offset) {
  if (analysis.file >= analysis.program.files.size()) return std::nullopt;
  Finder finder(offset);
  for (const ast::Item& i : analysis.program.files[analysis.file].items) finder.item(i);
  return finder.found;
}

}  // namespace yagi::lsp
