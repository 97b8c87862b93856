#include "yagi/syntax/syntax_tree.hpp"

#include <tree_sitter_yagi/yagi.h>

#include <cstdlib>
#include <limits>
#include <stdexcept>

namespace yagi::syntax {

std::string sexp(TSNode node) {
  char* raw = ts_node_string(node);
  std::string out(raw);
  std::free(raw);
  return out;
}

bool is_error(TSNode node) {
  // The 0.20 runtime has no ts_node_is_error; ERROR is the reserved symbol (TSSymbol)-1.
  return ts_node_symbol(node) == static_cast<TSSymbol>(-1);
}

namespace {

TreePtr run_parser(const std::string& text, const TSTree* old_tree) {
  if (text.size() > std::numeric_limits<uint32_t>::max()) {
    throw std::length_error("source text larger than 4 GiB");
  }
  ParserPtr parser = make_parser();
  TSTree* tree = ts_parser_parse_string(parser.get(), old_tree, text.data(),
                                        static_cast<uint32_t>(text.size()));
  if (tree == nullptr) {
    throw std::runtime_error("tree-sitter failed to parse");
  }
  return TreePtr(tree);
}

void collect_errors(TSNode node, std::vector<TSNode>& out) {
  if (ts_node_is_missing(node) || is_error(node)) {
    out.push_back(node);
    return;
  }
  if (!ts_node_has_error(node)) {
    return;
  }
  const uint32_t count = ts_node_child_count(node);
  for (uint32_t i = 0; i < count; ++i) {
    collect_errors(ts_node_child(node, i), out);
  }
}

}  // namespace

ParserPtr make_parser() {
  ParserPtr parser(ts_parser_new());
  if (!ts_parser_set_language(parser.get(), tree_sitter_yagi())) {
    throw std::runtime_error("the YAGI parser's ABI does not match the tree-sitter runtime");
  }
  return parser;
}

SyntaxTree SyntaxTree::parse(std::string text) {
  TreePtr tree = run_parser(text, nullptr);
  return SyntaxTree(std::move(text), std::move(tree));
}

SyntaxTree SyntaxTree::reparse(const SyntaxTree& old, std::string new_text) {
  TreePtr tree = run_parser(new_text, old.raw());
  return SyntaxTree(std::move(new_text), std::move(tree));
}

std::string_view SyntaxTree::text_of(TSNode node) const {
  const uint32_t start = ts_node_start_byte(node);
  const uint32_t end = ts_node_end_byte(node);
  if (start >= text_.size() || end <= start) {
    return {};
  }
  return std::string_view(text_).substr(start, end - start);
}

std::vector<TSNode> error_nodes(TSNode root) {
  std::vector<TSNode> out;
  collect_errors(root, out);
  return out;
}

}  // namespace yagi::syntax
