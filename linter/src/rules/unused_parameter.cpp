// L305: a parameter (or a setting action's external variable) that its action, procedure or
// event never reads. Callers must still pass a value that has no effect, or the body uses
// the wrong variable. There is no fix: dropping the parameter changes every call.

#include <unordered_map>

#include "rules.hpp"

namespace yagi::lint::rules {

namespace {

/// "action `goto`" for every declaration that has parameters, by declaration id.
std::unordered_map<ast::NodeId, std::string> owners(const RuleContext& cx) {
  std::unordered_map<ast::NodeId, std::string> out;
  for (const ast::Item* item : cx.program.items) {
    if (const auto* a = std::get_if<ast::ActionDecl>(&item->node)) {
      out.emplace(a->id, "action " + quoted(a->name.text));
    } else if (const auto* p = std::get_if<ast::ProcDecl>(&item->node)) {
      out.emplace(p->id, "procedure " + quoted(p->name.text));
    } else if (const auto* e = std::get_if<ast::EventDecl>(&item->node)) {
      out.emplace(e->id, "exogenous event " + quoted(e->name.text));
    }
  }
  return out;
}

void check(const RuleContext& cx, Reporter& out) {
  std::optional<std::unordered_map<ast::NodeId, std::string>> names;
  const auto& symbols = cx.model.symbols();
  for (sema::SymbolId id = 0; id < symbols.size(); ++id) {
    const sema::Symbol& symbol = symbols[id];
    if (symbol.kind != sema::SymbolKind::kParameter && symbol.kind != sema::SymbolKind::kExternal) {
      continue;
    }
    if (cx.model.occurrences(id).size() > 1) continue;
    if (!names) names = owners(cx);
    const auto owner = names->find(symbol.scope_owner);
    out.report(symbol.range,
               std::string(variable_kind_name(symbol.kind)) + " " + quoted("$" + symbol.name) +
                   " of " +
                   (owner == names->end() ? std::string("its declaration") : owner->second) +
                   " is never used");
  }
}

const FunctionRule kRule{{"L305", "unused-parameter", Level::kWarning, Category::kNames,
                          "a parameter or external variable is never used", "", false},
                         check};

}  // namespace

const Rule& unused_parameter() { return kRule; }

}  // namespace yagi::lint::rules
