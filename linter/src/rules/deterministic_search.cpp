// L202: a `search` whose block contains no choice point: no `pick` or `choose`, neither
// directly nor in any procedure it calls nor in the effect of any action it calls. There is
// only one way to run it, so planning finds nothing that running it online would not; it
// only costs a dry run. The unsafe fix removes the `search` wrapper (online, a failure part
// way has already acted; inside search it had not).

#include "rules.hpp"

namespace yagi::lint::rules {

namespace {

bool has_choice(const RuleContext& cx, const ast::Block& b) {
  for (const ast::Statement& s : b.statements) {
    using K = ast::Statement::Kind;
    if (s.kind == K::kPick || s.kind == K::kChoose) return true;
    if (s.kind == K::kCall && cx.facts.reaches_choice(s.name.text)) return true;
    if (has_choice(cx, s.body)) return true;
    if (s.else_body && has_choice(cx, *s.else_body)) return true;
    for (const ast::Block& branch : s.branches) {
      if (has_choice(cx, branch)) return true;
    }
  }
  return false;
}

void check(const RuleContext& cx, Reporter& out) {
  for (const At<ast::Statement>& at : cx.facts.searches) {
    const ast::Statement& s = *at.node;
    if (s.body.statements.empty() || has_choice(cx, s.body)) continue;
    Finding& f = out.report(s.keyword.valid() ? s.keyword : s.range,
                            "this search has no choice point (no `pick` or `choose`, also not "
                            "in what it calls): there is only one way to run its block, so "
                            "planning it first is pointless");
    const SourceRange body = s.body.range;
    if (body.valid() && body.file == s.range.file && s.range.bytes.begin < body.bytes.begin &&
        body.bytes.end < s.range.bytes.end) {
      f.diagnostic.fix = Fix{"run the block online without `search`",
                             {{{s.range.file, {s.range.bytes.begin, body.bytes.begin}}, ""},
                              {{s.range.file, {body.bytes.end, s.range.bytes.end}}, ""}}};
      f.applicability = Applicability::kUnsafe;
    }
  }
}

const FunctionRule kRule{
    {"L202", "deterministic-search", Level::kWarning, Category::kSearch,
     "a `search` block contains no `pick` or `choose`, so planning it is pointless", "unsafe",
     false},
    check};

}  // namespace

const Rule& deterministic_search() { return kRule; }

}  // namespace yagi::lint::rules
