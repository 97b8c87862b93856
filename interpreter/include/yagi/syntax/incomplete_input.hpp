#pragma once

// Whether a text is the beginning of a program that more lines would complete: an `action`,
// `proc`, `if`, ... without its `end`, a string or block comment still open, or an item
// whose text stops before its `;`. The console uses it to read a multi-line input.

#include <string_view>

namespace yagi::syntax {

/// True when `text` has a syntax error that lies at its end, so that appending text may
/// remove it; false for a complete text and for one with an error elsewhere.
bool is_incomplete_input(std::string_view text);

}  // namespace yagi::syntax
