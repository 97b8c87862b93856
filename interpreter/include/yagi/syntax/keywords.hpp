#pragma once

// The reserved words of the language (spec 1), in the spec's order: one list for the checker,
// the syntax messages and the language server's completion.

#include <span>
#include <string_view>

namespace yagi::syntax {

std::span<const std::string_view> keywords();

/// `word` is reserved. `for` (as in `end for`) is not in the spec's list, so it is not.
bool is_keyword(std::string_view word);

}  // namespace yagi::syntax
