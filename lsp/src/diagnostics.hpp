#pragma once

// The findings of an analysis (syntax, `yagi check`, lint) as LSP diagnostics of one file.

#include <string>

#include "analysis.hpp"
#include "convert.hpp"

namespace yagi::lsp {

/// Where the documentation lives: "<base>diagnostics.md#e020-undeclared-relation" for core
/// codes, "<base>rules/L101.md" for lint rules. Empty: no codeDescription.
struct DocsLinks {
  std::string base;
  std::string href(const std::string& code, const std::string& name) const;
};

/// One finding of the document of `analysis` as an LSP Diagnostic.
json to_lsp_diagnostic(const Analysis& analysis, const lint::Finding& finding,
                       const DocsLinks& links, Encoding encoding);

/// The diagnostics array for the document of `analysis`.
json to_lsp_diagnostics(const Analysis& analysis, const DocsLinks& links, Encoding encoding);

/// The default documentation base: the repository's docs/ as a file:// URI when the source
/// tree is present, else empty.
std::string default_docs_base();

}  // namespace yagi::lsp
