#pragma once

// Glob patterns for configuration (`exclude`, `per-file-ignores`) and `.gitignore` lines
// (the linter's file walk and the language server's workspace scan): `*` matches within one
// path segment, a `**` segment (`**/x`, `x/**`, `a/**/b`) any number of segments (other runs
// of stars are one `*`), `?` one character, `[...]` a character class (`[!...]` negated), and
// `\` escapes the next character. Memoised, so no pattern takes exponential time.

#include <string_view>

namespace yagi::lint {

bool glob_match(std::string_view pattern, std::string_view path);

}  // namespace yagi::lint
