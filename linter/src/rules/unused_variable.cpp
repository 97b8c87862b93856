// L306: a variable that is bound but never read: a local or global assigned with `$x = ...;`
// and never used, or a pattern variable (exists, all, pick, foreach, membership) that only
// binds. For a pattern variable the safe fix writes `_` ("don't care"), which matches exactly
// the same tuples.

#include "rules.hpp"

namespace yagi::lint::rules {

namespace {

void check(const RuleContext& cx, Reporter& out) {
  const auto& symbols = cx.model.symbols();
  for (sema::SymbolId id = 0; id < symbols.size(); ++id) {
    const sema::Symbol& symbol = symbols[id];
    const auto occurrences = [&] { return cx.model.occurrences(id); };
    if (symbol.kind == sema::SymbolKind::kBinder) {
      if (occurrences().size() > 1) continue;
      Finding& f = out.report(symbol.range, "pattern variable " + quoted("$" + symbol.name) +
                                                " is bound but never used; write `_` instead");
      f.diagnostic.fix =
          Fix{"replace " + quoted("$" + symbol.name) + " with `_`", {{symbol.range, "_"}}};
      f.applicability = Applicability::kSafe;
    } else if (symbol.kind == sema::SymbolKind::kLocal ||
               symbol.kind == sema::SymbolKind::kGlobal) {
      bool read = false;
      for (ast::NodeId occurrence : occurrences()) {
        read = read || cx.facts.variable_assignments.count(occurrence) == 0;
      }
      if (read) continue;
      Finding& f =
          out.report(symbol.range, std::string(variable_kind_name(symbol.kind)) + " " +
                                       quoted("$" + symbol.name) + " is assigned but never read");
      // Another program that includes this file may read the global.
      f.program_scoped = symbol.kind == sema::SymbolKind::kGlobal;
    }
  }
}

const FunctionRule kRule{{"L306", "unused-variable", Level::kWarning, Category::kNames,
                          "a variable is assigned or bound but never read", "safe", false},
                         check};

}  // namespace

const Rule& unused_variable() { return kRule; }

}  // namespace yagi::lint::rules
