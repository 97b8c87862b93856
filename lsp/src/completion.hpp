#pragma once

// textDocument/completion: inside a tuple literal whose relation is known, the domain values
// of the cursor's column; elsewhere keywords, relations, callables (with parameter snippets)
// and the variables in scope at the cursor (events are not offered: they are not called).

#include "analysis.hpp"
#include "convert.hpp"

namespace yagi::lsp {

json completion(const Analysis& analysis, uint32_t offset, Encoding encoding);

}  // namespace yagi::lsp
