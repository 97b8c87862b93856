#pragma once

// Small helpers the rules share for messages and text edits.

#include <cstdint>
#include <string>
#include <string_view>

#include "yagi/ast/ast.hpp"
#include "yagi/frontend/program.hpp"
#include "yagi/sema/model.hpp"

namespace yagi::lint {

/// "`text`": how messages quote source text.
std::string quoted(std::string_view text);

/// `{"a", "b", … (26 values)}`: a column's domain as messages show it.
std::string domain_text(const ast::Domain& domain);

bool domain_contains(const ast::Domain& domain, std::string_view value);

/// The range to delete to remove `range` from its file: the whole line (with its line break)
/// when nothing else but whitespace stands on it, else `range` plus the spaces before it.
SourceRange deletion_range(const frontend::Program& program, SourceRange range);

/// The kind of a variable symbol as messages name it ("parameter", "local variable", ...).
const char* variable_kind_name(sema::SymbolKind kind);

}  // namespace yagi::lint
