#pragma once

// Line-based unified diffs (`--diff`), computed with Myers' O(ND) algorithm.

#include <cstddef>
#include <string>
#include <string_view>

namespace yagi::format {

/// The unified diff from `before` to `after` with `context` lines of context, headed
/// `--- from` / `+++ to`; empty when the texts are equal. A last line without a line break is
/// marked `\ No newline at end of file`, as diff(1) does.
std::string unified_diff(std::string_view before, std::string_view after, const std::string& from,
                         const std::string& to, size_t context = 3);

}  // namespace yagi::format
