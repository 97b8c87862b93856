#pragma once

// textDocument/codeLens: "▶ Run program" above the document's first top-level statement,
// "▶ Run" above each procedure and "Evaluate" above each top-level test; the commands are
// the server's (commands.hpp): yagi.run and yagi.evaluate.

#include "analysis.hpp"
#include "convert.hpp"

namespace yagi::lsp {

json code_lenses(const Analysis& analysis, const std::string& uri, Encoding encoding);

}  // namespace yagi::lsp
