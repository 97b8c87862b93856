#pragma once

// textDocument/formatting through the formatter (yagi-fmt's library).

#include "convert.hpp"
#include "document.hpp"

namespace yagi::lsp {

/// The TextEdits that format `document`; an empty array when it is formatted already or has
/// syntax errors (the formatter refuses those); a RequestFailed error when the formatter's
/// safety check refused.
json format_document(const Document& document, const json& options, Encoding encoding);

}  // namespace yagi::lsp
