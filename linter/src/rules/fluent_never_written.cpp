// L403: a fluent that is read but never assigned anywhere: not at top level, not by an
// action's effect, not by an event, not by a procedure. It is always empty, so the
// conditions that read it are decided before the program runs.

#include "rules.hpp"

namespace yagi::lint::rules {

namespace {

void check(const RuleContext& cx, Reporter& out) {
  for (const sema::Symbol& symbol : cx.model.symbols()) {
    if (symbol.kind != sema::SymbolKind::kFluent) continue;
    if (cx.facts.reads.count(symbol.name) == 0 || cx.facts.writes.count(symbol.name) != 0) {
      continue;
    }
    out.report(symbol.range, "fluent " + quoted(symbol.name) +
                                 " is read but never assigned anywhere, so it is always empty");
  }
}

const FunctionRule kRule{{"L403", "fluent-never-written", Level::kWarning, Category::kEffects,
                          "a fluent is read but never assigned", "", true},
                         check};

}  // namespace

const Rule& fluent_never_written() { return kRule; }

}  // namespace yagi::lint::rules
