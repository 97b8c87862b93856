// L308: a parameter, external variable or local variable with the name of a global variable.
// Inside that body the global is out of reach; for a local it is worse: `$x = ...;` in a body
// creates a new local instead of changing the global (spec 8.2, 8.3), a classic slip for
// authors who expect an assignment to update the global.

#include <unordered_map>

#include "rules.hpp"

namespace yagi::lint::rules {

namespace {

void check(const RuleContext& cx, Reporter& out) {
  std::unordered_map<std::string, const sema::Symbol*> globals;
  for (const sema::Symbol& symbol : cx.model.symbols()) {
    if (symbol.kind == sema::SymbolKind::kGlobal) globals.emplace(symbol.name, &symbol);
  }
  if (globals.empty()) return;
  for (const sema::Symbol& symbol : cx.model.symbols()) {
    const bool local = symbol.kind == sema::SymbolKind::kLocal &&
                       cx.facts.variable_assignments.count(symbol.declaration) != 0;
    if (!local && symbol.kind != sema::SymbolKind::kParameter &&
        symbol.kind != sema::SymbolKind::kExternal) {
      continue;
    }
    const auto global = globals.find(symbol.name);
    if (global == globals.end()) continue;
    const std::string name = quoted("$" + symbol.name);
    std::string message = std::string(variable_kind_name(symbol.kind)) + " " + name +
                          " shadows the global variable " + name + " assigned at " +
                          cx.where(global->second->range);
    message += local ? ": this assignment creates a new local and leaves the global unchanged"
                     : ": the global cannot be read in this body";
    Finding& f = out.report(symbol.range, message);
    f.diagnostic.related.push_back({global->second->range, "the global variable"});
  }
}

const FunctionRule kRule{
    {"L308", "shadowed-variable", Level::kWarning, Category::kNames,
     "a parameter or local variable hides a global variable of the same name", "", true},
    check};

}  // namespace

const Rule& shadowed_variable() { return kRule; }

}  // namespace yagi::lint::rules
