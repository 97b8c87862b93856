#include "selection_range.hpp"

#include "yagi/syntax/selection.hpp"

namespace yagi::lsp {

json selection_ranges(const Document& document, const json& positions, Encoding encoding) {
  const std::string& text = document.text();
  const LineIndex& lines = document.lines();
  json out = json::array();
  for (const json& position : positions) {
    const uint32_t offset = lines.offset(text, from_position(position), encoding);
    const std::vector<ByteRange> chain = syntax::enclosing_ranges(document.tree(), offset);
    json selection = nullptr;
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
      json range{{"start", to_position(lines.position(text, it->begin, encoding))},
                 {"end", to_position(lines.position(text, it->end, encoding))}};
      json next{{"range", std::move(range)}};
      if (!selection.is_null()) next["parent"] = std::move(selection);
      selection = std::move(next);
    }
    out.push_back(std::move(selection));
  }
  return out;
}

}  // namespace yagi::lsp
