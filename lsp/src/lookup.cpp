#include "lookup.hpp"

namespace yagi::lsp {

std::optional<OccurrenceAt> occurrence_at(const Analysis& analysis, uint32_t offset) {
  std::optional<OccurrenceAt> best;
  for (ast::NodeId id = 1; id <= analysis.program.node_count; ++id) {
    const SourceRange* range = analysis.model.occurrence_range(id);
    if (range == nullptr || range->file != analysis.file) continue;
    if (offset < range->bytes.begin || offset > range->bytes.end) continue;
    const sema::Symbol* symbol = analysis.model.resolve(id);
    if (symbol == nullptr) continue;
    const uint32_t size = range->bytes.end - range->bytes.begin;
    if (best && best->range.bytes.end - best->range.bytes.begin <= size) continue;
    best = OccurrenceAt{id, *range, symbol,
                        static_cast<sema::SymbolId>(symbol - analysis.model.symbols().data())};
  }
  return best;
}

SourceRange item_range(const ast::Item& item) {
  return std::visit([](const auto& node) { return node.range; }, item.node);
}

}  // namespace yagi::lsp
