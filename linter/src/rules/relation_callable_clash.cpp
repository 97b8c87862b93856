// L307: a relation and an action or procedure with the same name. The language allows it
// (separate namespaces, spec 4), but `goto` the fluent and `goto()` the action in one program
// confuse readers and make messages such as "is not a declared action" harder to act on.

#include "rules.hpp"

namespace yagi::lint::rules {

namespace {

void check(const RuleContext& cx, Reporter& out) {
  for (const sema::Symbol& symbol : cx.model.symbols()) {
    if (symbol.kind != sema::SymbolKind::kFluent && symbol.kind != sema::SymbolKind::kFact) {
      continue;
    }
    const ast::ActionDecl* action = cx.model.action(symbol.name);
    const ast::ProcDecl* procedure = cx.model.procedure(symbol.name);
    if (action == nullptr && procedure == nullptr) continue;
    const SourceRange& other = action ? action->name.range : procedure->name.range;
    Finding& f =
        out.report(symbol.range, "relation " + quoted(symbol.name) + " has the same name as the " +
                                     (action ? "action" : "procedure") + " declared at " +
                                     cx.where(other) + "; rename one of them");
    f.diagnostic.related.push_back({other, "the callable"});
  }
}

const FunctionRule kRule{{"L307", "relation-callable-clash", Level::kWarning, Category::kNames,
                          "a relation and an action or procedure share a name", "", false},
                         check};

}  // namespace

const Rule& relation_callable_clash() { return kRule; }

}  // namespace yagi::lint::rules
