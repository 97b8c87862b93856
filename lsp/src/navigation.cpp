#include "navigation.hpp"

#include "lookup.hpp"

namespace yagi::lsp {

json definition(const Analysis& analysis, uint32_t offset, Encoding encoding) {
  const std::optional<OccurrenceAt> at = occurrence_at(analysis, offset);
  if (!at || !at->symbol->range.valid()) return nullptr;
  return to_location(analysis.program, at->symbol->range, encoding);
}

json references(const Analysis& analysis, uint32_t offset, bool include_declaration,
                Encoding encoding) {
  const std::optional<OccurrenceAt> at = occurrence_at(analysis, offset);
  if (!at) return nullptr;
  json out = json::array();
  for (ast::NodeId id : analysis.model.occurrences(at->symbol_id)) {
    const SourceRange* range = analysis.model.occurrence_range(id);
    if (range == nullptr) continue;
    if (!include_declaration && *range == at->symbol->range) continue;
    out.push_back(to_location(analysis.program, *range, encoding));
  }
  return out;
}

json document_highlight(const Analysis& analysis, uint32_t offset, Encoding encoding) {
  const std::optional<OccurrenceAt> at = occurrence_at(analysis, offset);
  if (!at) return nullptr;
  json out = json::array();
  for (ast::NodeId id : analysis.model.occurrences(at->symbol_id)) {
    const SourceRange* range = analysis.model.occurrence_range(id);
    if (range == nullptr || range->file != analysis.file) continue;
    // Kind Text: the model does not tell reads from writes.
    out.push_back({{"range", to_range(analysis.source(), range->bytes, encoding)}, {"kind", 1}});
  }
  return out;
}

}  // namespace yagi::lsp
