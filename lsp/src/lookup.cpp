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

std::string domain_text(const ast::Domain& domain, size_t max_values) {
  if (domain.is_string) return "String";
  std::string out = "{";
  for (size_t i = 0; i < domain.values.size(); ++i) {
    if (i == max_values) {
      out += ", … (" + std::to_string(domain.values.size()) + " values)";
      break;
    }
    if (i > 0) out += ", ";
    out += "\"" + domain.values[i].text + "\"";
  }
  return out + "}";
}

}  // namespace yagi::lsp
