#include "formatting.hpp"

#include "protocol/jsonrpc.hpp"
#include "yagi/format/format.hpp"

namespace yagi::lsp {

namespace {

format::FormatOptions settings_of(const json& options) {
  format::FormatOptions settings;
  if (options.is_object() && options.contains("tabSize")) {
    settings.indent = options["tabSize"].get<uint32_t>();
  }
  return settings;
}

json to_edits(const Document& document, const format::FormatResult& result, Encoding encoding) {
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

}  // namespace

json format_document(const Document& document, const json& options, Encoding encoding) {
  return to_edits(document, format::format_document(document.tree(), settings_of(options)),
                  encoding);
}

json format_document_range(const Document& document, ByteRange range, const json& options,
                           Encoding encoding) {
  return to_edits(document, format::format_items(document.tree(), range, settings_of(options)),
                  encoding);
}

}  // namespace yagi::lsp
