#pragma once

// textDocument/codeAction: the fixes the core and the linter attach to diagnostics (quick
// fixes; safe ones preferred), "declare this relation / action" for an undeclared name, and
// `source.fixAll.yagi`, every safe fix at once as `yagi-lint --fix` applies them.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "analysis.hpp"
#include "convert.hpp"
#include "diagnostics.hpp"

namespace yagi::lsp {

inline constexpr std::string_view kQuickFixKind = "quickfix";
inline constexpr std::string_view kFixAllKind = "source.fixAll.yagi";

/// The kinds a request asks for (`context.only`): none means every kind; a kind is asked for
/// when it is listed or one of its dot-separated prefixes is ("source" asks for
/// "source.fixAll.yagi").
struct CodeActionKinds {
  std::optional<std::vector<std::string>> only;
  bool allows(std::string_view kind) const;
};

/// The code actions for the diagnostics of `document` (the root of `analysis`) that touch the
/// byte range `range`, and the fix-all action when the document has safe fixes (and, without
/// `only`, one of them touches the range).
json code_actions(const Analysis& analysis, const Document& document, ByteRange range,
                  const CodeActionKinds& kinds, const DocsLinks& links, Encoding encoding);

}  // namespace yagi::lsp
