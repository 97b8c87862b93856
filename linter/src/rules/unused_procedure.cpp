// L303: a procedure is declared but never called. Dead declarations make a program harder to read
// and usually mean something was renamed or forgotten; in a file shared by several programs a
// declaration counts as used when any of them uses it (docs/linting.md, "Shared files").

#include "rules.hpp"

namespace yagi::lint::rules {

namespace {

void check(const RuleContext& cx, Reporter& out) {
  const auto& symbols = cx.model.symbols();
  for (sema::SymbolId id = 0; id < symbols.size(); ++id) {
    const sema::Symbol& symbol = symbols[id];
    if (!(symbol.kind == sema::SymbolKind::kProcedure)) continue;
    // The declaration is an occurrence of its own; a call from its own body (recursion) is
    // no use either; any other occurrence is.
    const ast::ProcDecl* decl = cx.model.procedure(symbol.name);
    size_t uses = 0;
    for (ast::NodeId occurrence : cx.model.occurrences(id)) {
      const SourceRange* at = cx.model.occurrence_range(occurrence);
      const bool inside = decl != nullptr && at != nullptr && at->file == decl->range.file &&
                          decl->range.bytes.begin <= at->bytes.begin &&
                          at->bytes.end <= decl->range.bytes.end;
      if (!inside) ++uses;
    }
    if (uses > 0) continue;
    out.report(symbol.range, std::string("procedure ") + quoted(symbol.name) +
                                 " is declared but never used: nothing calls it");
  }
}

const FunctionRule kRule{{"L303", "unused-procedure", Level::kWarning, Category::kNames,
                          "a procedure is declared but never called", "", true},
                         check};

}  // namespace

const Rule& unused_procedure() { return kRule; }

}  // namespace yagi::lint::rules
