#pragma once

// textDocument/selectionRange: for each position, the chain of enclosing syntax nodes from
// the concrete tree (the syntax layer's enclosing_ranges), innermost first, as nested
// SelectionRange objects.

#include "convert.hpp"
#include "document.hpp"

namespace yagi::lsp {

/// One SelectionRange per entry of `positions` (an array of LSP Positions), in order.
json selection_ranges(const Document& document, const json& positions, Encoding encoding);

}  // namespace yagi::lsp
