#pragma once

// Questions about a column's domain that the checker, the linter and the language server all
// ask, answered once.

#include <cstddef>
#include <string>
#include <string_view>

#include "yagi/ast/ast.hpp"

namespace yagi::ast {

/// `value` lies in the domain (`String` contains every value).
bool domain_contains(const Domain& domain, std::string_view value);

/// `String`, or `{"a", "b", …}` with at most `max_values` values and then
/// `, … (N values)`, as messages and hovers show a domain.
std::string domain_text(const Domain& domain, size_t max_values = 6);

}  // namespace yagi::ast
