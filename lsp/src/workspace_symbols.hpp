#pragma once

// workspace/symbol: the top-level declarations (relations, actions, procedures, events) of
// the open documents and of the workspace index (an open buffer wins over its file on disk),
// whose name contains the query as a case-insensitive subsequence. Best matches first (equal,
// prefix, substring, subsequence; then by name and URI), at most `limit`. Until the scan has
// finished it answers from what is indexed so far.

#include <string>
#include <string_view>

#include "convert.hpp"
#include "workspace.hpp"
#include "workspace_index.hpp"

namespace yagi::lsp {

/// `query` is a case-insensitive subsequence of `name` (the empty query matches everything).
bool subsequence_match(std::string_view query, std::string_view name);

json workspace_symbols(const Workspace& workspace, const WorkspaceIndex& index,
                       const std::string& query, Encoding encoding, size_t limit = 500);

}  // namespace yagi::lsp
