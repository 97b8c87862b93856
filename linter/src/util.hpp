#pragma once

// Small helpers the rules share for messages and text edits.

#include <cstdint>
#include <string>
#include <string_view>

#include "yagi/ast/ast.hpp"
#include "yagi/ast/domain.hpp"
#include "yagi/frontend/program.hpp"
#include "yagi/sema/model.hpp"

namespace yagi::lint {

/// "`text`": how messages quote source text.
std::string quoted(std::string_view text);

// A column's domain as messages show it, and membership: the core's, shared with the checker.
using ast::domain_contains;
using ast::domain_text;

/// The range to delete to remove `range` from its file: the whole line (with its line break)
/// when nothing else but whitespace stands on it, else `range` plus the spaces before it.
SourceRange deletion_range(const frontend::Program& program, SourceRange range);

/// The kind of a variable symbol as messages name it ("parameter", "local variable", ...).
const char* variable_kind_name(sema::SymbolKind kind);

}  // namespace yagi::lint
