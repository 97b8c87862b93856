// L102: `==` / `!=` between a variable bound by a pattern over a relation column with a finite
// domain and a constant outside that domain (or a variable bound over a disjoint domain). The
// variable's value always lies in the domain, so `==` is always false and `!=` always true:
// usually a misspelt constant.

#include <unordered_map>

#include "rules.hpp"

namespace yagi::lint::rules {

namespace {

struct Bound {
  const ast::RelationDecl* relation;
  size_t column;
  SourceRange at;
};

class Comparisons : public Visitor {
 public:
  explicit Comparisons(const sema::SemanticModel& model) : model_(model) {}

  void tuple(const ast::Tuple& t, TupleRole role, const ast::RelationDecl* relation,
             const Place&) override {
    if (role != TupleRole::kPattern || relation == nullptr) return;
    if (t.elements.size() != relation->columns.size()) return;
    for (size_t column = 0; column < t.elements.size(); ++column) {
      const ast::Atom& atom = t.elements[column];
      if (atom.kind != ast::Atom::Kind::kVariable || relation->columns[column].is_string) continue;
      const sema::Symbol* symbol = model_.resolve(atom.id);
      // Only the occurrence that binds the variable gives it its domain.
      if (symbol != nullptr && symbol->kind == sema::SymbolKind::kBinder &&
          symbol->declaration == atom.id) {
        bound_.emplace(symbol, Bound{relation, column, atom.range});
      }
    }
  }

  void formula(const ast::Formula& f, const Place&) override {
    if (f.kind != ast::Formula::Kind::kCompare) return;
    if (f.op != ast::CompareOp::kEq && f.op != ast::CompareOp::kNe) return;
    if (f.lhs.value && f.rhs.value) compares_.push_back(&f);
  }

  const Bound* bound(const ast::ValueExpr& value) const {
    if (value.parts.size() != 1 || value.parts[0].kind != ast::Atom::Kind::kVariable) {
      return nullptr;
    }
    const sema::Symbol* symbol = model_.resolve(value.parts[0].id);
    const auto it = bound_.find(symbol);
    return it == bound_.end() ? nullptr : &it->second;
  }

  std::vector<const ast::Formula*> compares_;

 private:
  const sema::SemanticModel& model_;
  std::unordered_map<const sema::Symbol*, Bound> bound_;
};

const ast::Domain& domain_of(const Bound& b) { return b.relation->columns[b.column]; }

std::string described(const Bound& b, const std::string& variable, const RuleContext& cx) {
  return quoted(variable) + " is bound at " + cx.where(b.at) + " from column " +
         std::to_string(b.column + 1) + " of " + quoted(b.relation->name.text) + " " +
         domain_text(domain_of(b));
}

bool disjoint(const ast::Domain& a, const ast::Domain& b) {
  for (const ast::DomainValue& v : a.values) {
    if (domain_contains(b, v.text)) return false;
  }
  return true;
}

void check(const RuleContext& cx, Reporter& out) {
  Comparisons comparisons(cx.model);
  walk_program(cx.program, cx.model, comparisons);
  for (const ast::Formula* f : comparisons.compares_) {
    const std::string outcome = f->op == ast::CompareOp::kEq ? "so this `==` is always false"
                                                             : "so this `!=` is always true";
    const Bound* left = comparisons.bound(*f->lhs.value);
    const Bound* right = comparisons.bound(*f->rhs.value);
    const auto left_value = constant_value(*f->lhs.value);
    const auto right_value = constant_value(*f->rhs.value);
    auto name = [](const ast::ValueExpr& v) { return "$" + v.parts[0].text; };
    if (left != nullptr && right_value && !domain_contains(domain_of(*left), *right_value)) {
      out.report(f->rhs.range(), described(*left, name(*f->lhs.value), cx) + ", never \"" +
                                     *right_value + "\", " + outcome);
    } else if (right != nullptr && left_value && !domain_contains(domain_of(*right), *left_value)) {
      out.report(f->lhs.range(), described(*right, name(*f->rhs.value), cx) + ", never \"" +
                                     *left_value + "\", " + outcome);
    } else if (left != nullptr && right != nullptr &&
               disjoint(domain_of(*left), domain_of(*right))) {
      out.report(f->range, described(*left, name(*f->lhs.value), cx) + " and " +
                               described(*right, name(*f->rhs.value), cx) +
                               "; the domains have no value in common, " + outcome);
    }
  }
}

const FunctionRule kRule{
    {"L102", "impossible-comparison", Level::kWarning, Category::kDomains,
     "a variable bound from a finite domain is compared with a value outside it", "", false},
    check};

}  // namespace

const Rule& impossible_comparison() { return kRule; }

}  // namespace yagi::lint::rules
