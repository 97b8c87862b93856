#pragma once

// A canonical text of a block: the same for two blocks exactly when they are the same code,
// whatever their layout, comments, shorthand or parentheses. Used to compare `if` branches.

#include <string>

#include "yagi/ast/ast.hpp"

namespace yagi::lint {

std::string canonical(const ast::Block& block);

}  // namespace yagi::lint
