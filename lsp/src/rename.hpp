#pragma once

// prepareRename and rename of relations, callables (actions, procedures), events and
// variables, over every program that holds the symbol (cross_file.hpp). A new name is
// refused (RequestFailed, with the reason) when it is not an identifier, is a reserved word,
// or would clash: relations share one namespace, actions and procedures another, events a
// third (spec 3, 4; a relation may share its name with a callable); a variable clashes with
// another variable of the same scope, and with a global used in its scope (or, renaming a
// global, with a variable of a scope that uses the global).

#include <string>

#include "analysis.hpp"
#include "convert.hpp"
#include "workspace.hpp"
#include "workspace_index.hpp"

namespace yagi::lsp {

/// {range, placeholder} of the symbol under the cursor; null on whitespace, literals,
/// comments and unresolved names; RequestFailed on a keyword.
json prepare_rename(const Analysis& analysis, uint32_t offset, Encoding encoding);

/// The WorkspaceEdit renaming the symbol under the cursor to `new_name` (for a variable,
/// with or without `$`): `documentChanges` with the versions of open documents (null for
/// files read from disk) when `document_changes`, else `changes`.
json rename(Workspace& workspace, const WorkspaceIndex& index, const Document& document,
            uint32_t offset, const std::string& new_name, Encoding encoding, bool document_changes);

/// Why `name` cannot be the new name of a symbol (a variable when `variable`; `name` is
/// without `$`), or empty when it can.
std::string invalid_name_reason(const std::string& name, bool variable);

}  // namespace yagi::lsp
