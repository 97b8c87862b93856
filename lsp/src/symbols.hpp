#pragma once

// textDocument/documentSymbol: the declarations of the document, hierarchical (relations with
// their columns, callables and events with their parameters), and its includes.

#include "analysis.hpp"
#include "convert.hpp"

namespace yagi::lsp {

json document_symbols(const Analysis& analysis, Encoding encoding);

}  // namespace yagi::lsp
