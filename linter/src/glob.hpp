#pragma once

// Glob patterns for configuration (`exclude`, `per-file-ignores`) and `.gitignore` lines:
// `*` matches within one path segment, `**` across segments, `?` one character, `[...]` a
// character class (`[!...]` negated).

#include <string_view>

namespace yagi::lint {

bool glob_match(std::string_view pattern, std::string_view path);

}  // namespace yagi::lint
