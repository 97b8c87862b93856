#pragma once

// textDocument/formatting and rangeFormatting through the formatter (yagi-fmt's library).

#include "convert.hpp"
#include "document.hpp"

namespace yagi::lsp {

/// The TextEdits that format `document`; an empty array when it is formatted already or has
/// syntax errors (the formatter refuses those); a RequestFailed error when the formatter's
/// safety check refused.
json format_document(const Document& document, const json& options, Encoding encoding);

/// textDocument/rangeFormatting: the edits that format the top-level items the byte range
/// `range` touches (format::format_items); the same refusals as format_document.
json format_document_range(const Document& document, ByteRange range, const json& options,
                           Encoding encoding);

}  // namespace yagi::lsp
