#pragma once

// textDocument/foldingRange: declarations and block statements spanning several lines.

#include "analysis.hpp"
#include "convert.hpp"

namespace yagi::lsp {

json folding_ranges(const Analysis& analysis, Encoding encoding);

}  // namespace yagi::lsp
