#pragma once

// The concrete syntax tree of one YAGI source text, as tree-sitter produced it.
//
// This is the only layer that sees tree-sitter: the formatter walks the concrete tree (it needs
// every token and comment), everything else works on the AST lowered from it.

#include <tree_sitter/api.h>

#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace yagi::syntax {

struct TreeDeleter {
  void operator()(TSTree* tree) const noexcept { ts_tree_delete(tree); }
};

struct ParserDeleter {
  void operator()(TSParser* parser) const noexcept { ts_parser_delete(parser); }
};

using TreePtr = std::unique_ptr<TSTree, TreeDeleter>;
using ParserPtr = std::unique_ptr<TSParser, ParserDeleter>;

/// A new tree-sitter parser set to the YAGI language.
ParserPtr make_parser();

/// A parsed source text. Owns its text, so the tree's byte offsets stay valid.
class SyntaxTree {
 public:
  /// Parses `text` from scratch.
  static SyntaxTree parse(std::string text);

  /// Reparses `new_text` reusing `old` (which must already have been edited with
  /// ts_tree_edit to describe the change from its text to `new_text`).
  static SyntaxTree reparse(const SyntaxTree& old, std::string new_text);

  TSNode root() const { return ts_tree_root_node(tree_.get()); }
  const std::string& text() const { return text_; }
  TSTree* raw() const { return tree_.get(); }

  /// The source text a node covers.
  std::string_view text_of(TSNode node) const;

  bool has_errors() const { return ts_node_has_error(root()); }

 private:
  SyntaxTree(std::string text, TreePtr tree) : text_(std::move(text)), tree_(std::move(tree)) {}

  std::string text_;
  TreePtr tree_;
};

/// A node as tree-sitter's S-expression (named nodes, fields, MISSING), e.g. to compare trees.
std::string sexp(TSNode node);

/// True for an ERROR node (not for a MISSING one).
bool is_error(TSNode node);

/// Every ERROR and MISSING node of a tree, in document order. ERROR nodes nested inside
/// another ERROR are not listed again.
std::vector<TSNode> error_nodes(TSNode root);

}  // namespace yagi::syntax
