// L402: a fact that is read but that no top-level statement assigns. Facts may only be set by
// top-level statements (spec 3), and a relation starts empty, so this one is empty forever:
// every test of it is false and every loop over it does nothing.

#include "rules.hpp"

namespace yagi::lint::rules {

namespace {

void check(const RuleContext& cx, Reporter& out) {
  for (const sema::Symbol& symbol : cx.model.symbols()) {
    if (symbol.kind != sema::SymbolKind::kFact) continue;
    if (cx.facts.reads.count(symbol.name) == 0) continue;  // unused: L301's finding
    bool initialised = false;
    if (const auto it = cx.facts.writes.find(symbol.name); it != cx.facts.writes.end()) {
      for (const auto& w : it->second) {
        initialised = initialised || w.place.section == Section::kTopLevel;
      }
    }
    if (initialised) continue;
    out.report(symbol.range, "fact " + quoted(symbol.name) +
                                 " is read but never initialised: no top-level statement "
                                 "assigns it, so it is always empty");
  }
}

const FunctionRule kRule{{"L402", "fact-never-initialised", Level::kWarning, Category::kEffects,
                          "a fact is read but no top-level statement assigns it", "", true},
                         check};

}  // namespace

const Rule& fact_never_initialised() { return kRule; }

}  // namespace yagi::lint::rules
