// L104: a value listed in a finite domain that the program never uses: no constant anywhere
// is that string, and the column only ever receives constants (no variable, `_` or other
// relation flows into it), so no tuple can ever hold the value. Often a leftover or a typo
// in the domain. Domains with a `...` range are left alone: a range names a family of
// values on purpose. A value that some other relation's open column can hold (it is in that
// column's domain) is part of the program's world and counts as used, so a domain shared by
// several relations (floors, puck states) is not reported where one of them is literal-only.

#include <set>

#include "rules.hpp"

namespace yagi::lint::rules {

namespace {

/// Columns that can receive values the program does not spell out as constants.
class OpenColumns : public Visitor {
 public:
  void tuple(const ast::Tuple& t, TupleRole role, const ast::RelationDecl* relation,
             const Place&) override {
    if (role != TupleRole::kAdded || relation == nullptr) return;
    for (size_t column = 0; column < t.elements.size(); ++column) {
      if (t.elements[column].kind != ast::Atom::Kind::kString) open.emplace(relation, column);
    }
  }

  void statement(const ast::Statement& s, const ast::Block*, const Place&) override {
    if (s.kind != ast::Statement::Kind::kFluentAssign || !s.set_value) return;
    if (s.assign_op == ast::AssignOp::kRemove || !adds_relation(*s.set_value)) return;
    whole.insert(s.name.text);
  }

  std::set<std::pair<const ast::RelationDecl*, size_t>> open;
  std::set<std::string> whole;  // relations assigned from other relations: every column open

 private:
  static bool adds_relation(const ast::SetExpr& set) {
    switch (set.kind) {
      case ast::SetExpr::Kind::kRelation:
        return true;
      case ast::SetExpr::Kind::kLiteral:
        return false;
      case ast::SetExpr::Kind::kUnion:
        return (set.left && adds_relation(*set.left)) || (set.right && adds_relation(*set.right));
      case ast::SetExpr::Kind::kDifference:
        return set.left && adds_relation(*set.left);
    }
    return false;
  }
};

void check(const RuleContext& cx, Reporter& out) {
  OpenColumns columns;
  walk_program(cx.program, cx.model, columns);
  std::set<std::string> live;  // values an open column may hold
  for (const ast::Item* item : cx.program.items) {
    const auto* decl = std::get_if<ast::RelationDecl>(&item->node);
    if (decl == nullptr) continue;
    const bool whole = columns.whole.count(decl->name.text) != 0;
    for (size_t column = 0; column < decl->columns.size(); ++column) {
      if (!whole && columns.open.count({decl, column}) == 0) continue;
      for (const ast::DomainValue& v : decl->columns[column].values) live.insert(v.text);
    }
  }
  for (const ast::Item* item : cx.program.items) {
    const auto* decl = std::get_if<ast::RelationDecl>(&item->node);
    if (decl == nullptr || columns.whole.count(decl->name.text) != 0) continue;
    if (cx.model.relation(decl->name.text) != decl) continue;  // a redeclaration (E025)
    for (size_t column = 0; column < decl->columns.size(); ++column) {
      const ast::Domain& domain = decl->columns[column];
      if (domain.is_string || columns.open.count({decl, column}) != 0) continue;
      bool has_range = false;
      for (const ast::DomainValue& v : domain.values) has_range = has_range || v.from_range;
      if (has_range) continue;
      std::set<std::string> reported;
      for (const ast::DomainValue& v : domain.values) {
        if (cx.facts.constants.count(v.text) != 0 || live.count(v.text) != 0) continue;
        if (!reported.insert(v.text).second) continue;
        out.report(v.range, "\"" + v.text + "\" is in the domain of column " +
                                std::to_string(column + 1) + " of " + quoted(decl->name.text) +
                                " but is never used: no constant in the program is \"" + v.text +
                                "\", the column only receives constants, and no column that "
                                "receives other values has it in its domain");
      }
    }
  }
}

const FunctionRule kRule{
    {"L104", "unused-domain-value", Level::kInfo, Category::kDomains,
     "a value of a finite domain is never used anywhere in the program", "", true},
    check};

}  // namespace

const Rule& unused_domain_value() { return kRule; }

}  // namespace yagi::lint::rules
