#pragma once

// Shared by the formatter tests and the fuzz targets (which have no doctest): what a text
// means, as an AST that compares equal to the AST of its formatting.

#include <string>

#include "yagi/ast/ast.hpp"

namespace yagi::test_common {

/// The lowered AST of a text, doc comment lines without trailing blanks
/// (`ast::trim_doc_comment_lines`): the AST keeps doc comments verbatim, the formatter trims
/// them.
ast::File comparable_ast(const std::string& text);

}  // namespace yagi::test_common
