#pragma once

// Every lint rule, in code order. Codes: L1xx fluent domains, L2xx search safety, L3xx names,
// L4xx effects and facts, L5xx style, L9xx suppression comments (docs/linting.md).

#include <span>
#include <string_view>

#include "yagi/lint/rule.hpp"

namespace yagi::lint {

std::span<const Rule* const> all_rules();

/// A rule by code ("L101") or name ("argument-outside-domain"); nullptr if there is none.
const Rule* find_rule(std::string_view code_or_name);

/// The codes of the suppression rules, which the suppression pass reports itself.
inline constexpr std::string_view kUnusedSuppression = "L901";
inline constexpr std::string_view kInvalidSuppression = "L902";

}  // namespace yagi::lint
