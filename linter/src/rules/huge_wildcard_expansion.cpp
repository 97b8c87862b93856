// L103: `_` in an assigned set stands for every value of its column's domain (spec 7); several
// `_` multiply. An expansion past `max-expansion` tuples (default 10,000) makes one
// assignment write a huge table: almost always a mistake, and slow. (`_` over a `String`
// column is the core's error E061.)

#include <limits>

#include "rules.hpp"

namespace yagi::lint::rules {

namespace {

class Expansions : public Visitor {
 public:
  Expansions(const RuleContext& cx, Reporter& out) : cx_(cx), out_(out) {}

  void tuple(const ast::Tuple& t, TupleRole role, const ast::RelationDecl* relation,
             const Place&) override {
    if (relation == nullptr || (role != TupleRole::kAdded && role != TupleRole::kRemoved)) return;
    if (t.elements.size() != relation->columns.size()) return;
    uint64_t tuples = 1;
    std::string product;
    for (size_t column = 0; column < t.elements.size(); ++column) {
      const ast::Domain& domain = relation->columns[column];
      if (t.elements[column].kind != ast::Atom::Kind::kWildcard || domain.is_string) continue;
      const uint64_t n = domain.values.size();
      // Saturate: only "more than the limit" matters.
      tuples = n != 0 && tuples > std::numeric_limits<uint64_t>::max() / n
                   ? std::numeric_limits<uint64_t>::max()
                   : tuples * n;
      product += (product.empty() ? "" : " × ") + std::to_string(n);
    }
    if (product.empty() || tuples <= cx_.options.max_expansion) return;
    out_.report(t.range,
                "`_` here stands for " + product + " = " +
                    (tuples == std::numeric_limits<uint64_t>::max() ? std::string("more than 10^19")
                                                                    : std::to_string(tuples)) +
                    " tuples of " + quoted(relation->name.text) +
                    " (more than max-expansion = " + std::to_string(cx_.options.max_expansion) +
                    "); write the tuples meant, or narrow the domains");
  }

 private:
  const RuleContext& cx_;
  Reporter& out_;
};

void check(const RuleContext& cx, Reporter& out) {
  Expansions expansions(cx, out);
  walk_program(cx.program, cx.model, expansions);
}

const FunctionRule kRule{
    {"L103", "huge-wildcard-expansion", Level::kWarning, Category::kDomains,
     "a `_` in an assigned set expands to more tuples than `max-expansion`", "", false},
    check};

}  // namespace

const Rule& huge_wildcard_expansion() { return kRule; }

}  // namespace yagi::lint::rules
