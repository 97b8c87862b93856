#pragma once

// textDocument/hover: the declaration's signature, the domain of each column, the doc comment.

#include "analysis.hpp"
#include "convert.hpp"

namespace yagi::lsp {

/// The Hover result (null when the cursor is on nothing resolved).
json hover(const Analysis& analysis, uint32_t offset, Encoding encoding);

}  // namespace yagi::lsp
