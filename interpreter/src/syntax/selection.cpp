#include "yagi/syntax/selection.hpp"

#include <algorithm>
#include <cctype>
#include <optional>

namespace yagi::syntax {
namespace {

ByteRange range_of(TSNode node) { return {ts_node_start_byte(node), ts_node_end_byte(node)}; }

bool is_empty(TSNode node) { return ts_node_end_byte(node) <= ts_node_start_byte(node); }

/// The deepest node whose bytes hold `byte` (start <= byte < end), or the root when no
/// child does. Walks with a cursor: ts_node_child is linear in the index on this runtime.
TSNode deepest_holding(TSNode root, uint32_t byte) {
  TSTreeCursor cursor = ts_tree_cursor_new(root);
  TSNode found = root;
  bool descended = true;
  while (descended && ts_tree_cursor_goto_first_child(&cursor)) {
    descended = false;
    do {
      const TSNode child = ts_tree_cursor_current_node(&cursor);
      if (is_empty(child)) continue;
      if (ts_node_start_byte(child) <= byte && byte < ts_node_end_byte(child)) {
        found = child;
        descended = true;
        break;
      }
      if (ts_node_start_byte(child) > byte) break;
    } while (ts_tree_cursor_goto_next_sibling(&cursor));
  }
  ts_tree_cursor_delete(&cursor);
  return found;
}

/// A name, variable or literal token: what a cursor right behind it most likely means.
bool is_word(const SyntaxTree& tree, TSNode node) {
  if (ts_node_child_count(node) != 0) return false;
  const std::string_view text = tree.text_of(node);
  if (text.empty()) return false;
  const unsigned char first = static_cast<unsigned char>(text.front());
  return std::isalnum(first) != 0 || first == '$' || first == '"' || first == '_';
}

}  // namespace

std::vector<ByteRange> enclosing_ranges(const SyntaxTree& tree, uint32_t offset) {
  const uint32_t size = static_cast<uint32_t>(tree.text().size());
  offset = std::min(offset, size);
  const TSNode root = tree.root();

  std::optional<TSNode> start;
  if (offset < size) {
    const TSNode at = deepest_holding(root, offset);
    if (!ts_node_eq(at, root)) start = at;
  }
  if (offset > 0) {
    const TSNode before = deepest_holding(root, offset - 1);
    const bool ends_here = ts_node_end_byte(before) == offset && !ts_node_eq(before, root);
    // Right behind a name or literal, that token; in white space right behind any token
    // (or at the end of the text), that token too.
    const bool no_token_here = !start || ts_node_child_count(*start) != 0;
    if (ends_here && ((is_word(tree, before) && (no_token_here || !is_word(tree, *start))) ||
                      (no_token_here && ts_node_child_count(before) == 0))) {
      start = before;
    }
  }

  std::vector<ByteRange> out;
  for (TSNode node = start.value_or(root); !ts_node_is_null(node); node = ts_node_parent(node)) {
    if (is_empty(node)) continue;
    const ByteRange r = range_of(node);
    if (!out.empty()) {
      const ByteRange& last = out.back();
      if (r == last || r.begin > last.begin || r.end < last.end) continue;
    }
    out.push_back(r);
  }
  const ByteRange whole{0, size};
  if (out.empty() || out.back() != whole) out.push_back(whole);
  return out;
}

}  // namespace yagi::syntax
