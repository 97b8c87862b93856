#include "formatting.hpp"

#include "protocol/jsonrpc.hpp"
#include "yagi/format/format.hpp"

namespace yagi::lsp {

json format_document(const Document& document, const json& options, Encoding encoding) {
  format::FormatOptions settings;
  if (options.is_object() && options.contains("tabSize")) {
    settings.indent = options["tabSize"].get<uint32_t>();
  }
  const format::FormatResult result = format::format_document(document.tree(), settings);
  json edits = json::array();
  if (result.status == format::Status::kRefused) {
    throw protocol::RequestError(protocol::ErrorCode::kRequestFailed,
                                 "the formatter refused this document (a formatter bug)");
  }
  if (!result.ok()) return edits;
  const std::string& text = document.text();
  for (const format::Edit& e : result.edits) {
    edits.push_back(
        {{"range",
          {{"start", to_position(document.lines().position(text, e.range.begin, encoding))},
           {"end", to_position(document.lines().position(text, e.range.end, encoding))}}},
         {"newText", e.new_text}});
  }
  return edits;
}

}  // namespace yagi::lsp
