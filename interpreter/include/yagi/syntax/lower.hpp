#pragma once

// Lowering: the concrete syntax tree of one file -> the typed AST (ast.hpp).

#include "yagi/ast/ast.hpp"
#include "yagi/diagnostics/diagnostic.hpp"
#include "yagi/syntax/syntax_tree.hpp"

namespace yagi::syntax {

/// Hands out NodeIds unique across every file of a program. Ids start at 1 (0 is kNoNode).
class NodeIdAllocator {
 public:
  ast::NodeId next() { return ++last_; }
  ast::NodeId count() const { return last_; }

 private:
  ast::NodeId last_ = ast::kNoNode;
};

/// Lowers every top-level item of `tree` (the text of file `file`). Never fails: regions with
/// syntax errors (ERROR nodes, missing children) lower to what can be recovered, or are
/// skipped; syntax errors themselves are reported by syntax_diagnostics(). Lowering reports
/// only what it alone can see: malformed `...` ranges (E060), and nesting deeper than 1000
/// levels (E001), which is cut off so that no input can overflow the stack.
ast::File lower(const SyntaxTree& tree, FileId file, NodeIdAllocator& ids,
                DiagnosticList& diagnostics);

}  // namespace yagi::syntax
