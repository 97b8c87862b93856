#pragma once

// The findings of an analysis (syntax, `yagi check`, lint) as LSP diagnostics of one file.

#include <optional>
#include <string>
#include <vector>

#include "analysis.hpp"
#include "convert.hpp"

namespace yagi::lsp {

/// Where the documentation lives: "<base>diagnostics.md#e020-undeclared-relation" for core
/// codes, "<base>rules/L101.md" for lint rules. Empty: no codeDescription.
struct DocsLinks {
  std::string base;
  std::string href(const std::string& code, const std::string& name) const;
};

/// One published diagnostic: its LSP form and where it lies in the document's bytes (so it
/// can follow later edits while the next analysis is pending).
struct LspDiagnostic {
  ByteRange bytes;
  bool syntax = false;  // from the parser (E001–E005), not from resolution or the linter
  json item;
  /// `item` serialized without its range and outer braces (`"severity":1,...`): publishing
  /// thousands of findings again after an edit only serializes their moved ranges.
  std::string body;
};

/// The params of a publishDiagnostics notification as JSON text, each range computed from
/// its `bytes` in `text` (the document as it is now).
std::string publish_params(const std::string& uri, int version,
                           const std::vector<LspDiagnostic>& diagnostics, const LineIndex& lines,
                           std::string_view text, Encoding encoding);

/// One finding of the document of `analysis` as an LSP Diagnostic.
json to_lsp_diagnostic(const Analysis& analysis, const lint::Finding& finding,
                       const DocsLinks& links, Encoding encoding);

/// The diagnostics of the document of `analysis`: syntax, `yagi check` and lint findings.
std::vector<LspDiagnostic> lsp_diagnostics(const Analysis& analysis, const DocsLinks& links,
                                           Encoding encoding);
/// The syntax diagnostics of `document`'s current tree alone (cheap: no loading or analysis).
std::vector<LspDiagnostic> syntax_diagnostics(const Document& document, const DocsLinks& links,
                                              Encoding encoding);
/// At most this many diagnostics are published per document (the command line's
/// `--max-per-file` is 200): a file with ten thousand syntax errors would otherwise cost the
/// client and the server tens of megabytes for a list nobody reads.
inline constexpr size_t kMaxPublishedDiagnostics = 1000;

/// Keeps at most `max` of `diagnostics` — errors first, then warnings, information, hints,
/// each in document order — in document order, followed by one information diagnostic
/// "N more diagnostics not shown" at the first one left out. The summary is marked `syntax`
/// so that it is not carried through edits like a semantic finding.
void limit_diagnostics(std::vector<LspDiagnostic>& diagnostics,
                       size_t max = kMaxPublishedDiagnostics);
/// The `diagnostics` array of a publishDiagnostics notification (the items are moved).
json to_json(std::vector<LspDiagnostic>&& diagnostics);
/// Shorthand: to_json(lsp_diagnostics(...)).
json to_lsp_diagnostics(const Analysis& analysis, const DocsLinks& links, Encoding encoding);

/// Where `range` lies after `edit`: shifted when it is behind the edit, unchanged before it,
/// nullopt when the edit touches it (the finding may no longer hold).
std::optional<ByteRange> shift_through(ByteRange range, const ByteEdit& edit);

/// The default documentation base: the repository's docs/ as a file:// URI when the source
/// tree is present, else empty.
std::string default_docs_base();

}  // namespace yagi::lsp
