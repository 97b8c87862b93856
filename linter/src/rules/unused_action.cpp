// L302: an action is declared but never called. Dead declarations make a program harder to read and
// usually mean something was renamed or forgotten; in a file shared by several programs a
// declaration counts as used when any of them uses it (docs/linting.md, "Shared files").

#include "rules.hpp"

namespace yagi::lint::rules {

namespace {

void check(const RuleContext& cx, Reporter& out) {
  const auto& symbols = cx.model.symbols();
  for (sema::SymbolId id = 0; id < symbols.size(); ++id) {
    const sema::Symbol& symbol = symbols[id];
    if (!(symbol.kind == sema::SymbolKind::kAction)) continue;
    // The declaration is an occurrence of its own; any other is a use.
    if (cx.model.occurrences(id).size() > 1) continue;
    out.report(symbol.range, std::string("action ") + quoted(symbol.name) +
                                 " is declared but never used: nothing calls it");
  }
}

const FunctionRule kRule{{"L302", "unused-action", Level::kWarning, Category::kNames,
                          "an action is declared but never called", "", true},
                         check};

}  // namespace

const Rule& unused_action() { return kRule; }

}  // namespace yagi::lint::rules
