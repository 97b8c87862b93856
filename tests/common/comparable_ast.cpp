#include "comparable_ast.hpp"

#include "yagi/ast/equal.hpp"
#include "yagi/syntax/lower.hpp"
#include "yagi/syntax/syntax_tree.hpp"

namespace yagi::test_common {

ast::File comparable_ast(const std::string& text) {
  const auto tree = syntax::SyntaxTree::parse(text);
  syntax::NodeIdAllocator ids;
  DiagnosticList diagnostics;
  ast::File file = syntax::lower(tree, 0, ids, diagnostics);
  ast::trim_doc_comment_lines(file);
  return file;
}

}  // namespace yagi::test_common
