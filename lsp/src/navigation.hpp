#pragma once

// definition, references and documentHighlight: all from the semantic model's resolution.

#include "analysis.hpp"
#include "convert.hpp"

namespace yagi::lsp {

json definition(const Analysis& analysis, uint32_t offset, Encoding encoding);
json references(const Analysis& analysis, uint32_t offset, bool include_declaration,
                Encoding encoding);
json document_highlight(const Analysis& analysis, uint32_t offset, Encoding encoding);

}  // namespace yagi::lsp
