// L301: a fluent or fact is declared but never used. Dead declarations make a program harder to
// read and usually mean something was renamed or forgotten; in a file shared by several programs a
// declaration counts as used when any of them uses it (docs/linting.md, "Shared files").

#include "rules.hpp"

namespace yagi::lint::rules {

namespace {

void check(const RuleContext& cx, Reporter& out) {
  const auto& symbols = cx.model.symbols();
  for (sema::SymbolId id = 0; id < symbols.size(); ++id) {
    const sema::Symbol& symbol = symbols[id];
    if (!(symbol.kind == sema::SymbolKind::kFluent || symbol.kind == sema::SymbolKind::kFact))
      continue;
    // The declaration is an occurrence of its own; any other is a use.
    if (cx.model.occurrences(id).size() > 1) continue;
    out.report(symbol.range,
               std::string(symbol.kind == sema::SymbolKind::kFact ? "fact " : "fluent ") +
                   quoted(symbol.name) +
                   " is declared but never used: it is never read, assigned or printed");
  }
}

const FunctionRule kRule{{"L301", "unused-relation", Level::kWarning, Category::kNames,
                          "a fluent or fact is declared but never used", "", true},
                         check};

}  // namespace

const Rule& unused_relation() { return kRule; }

}  // namespace yagi::lint::rules
