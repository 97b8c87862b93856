#include "document.hpp"

#include <utility>

namespace yagi::lsp {
namespace {

/// The tree-sitter point (row, byte column) of a byte offset.
TSPoint point_of(const LineIndex& lines, std::string_view text, uint32_t offset) {
  const Position p = lines.position(text, offset, Encoding::kUtf8);
  return TSPoint{p.line, p.column};
}

/// The point reached after writing `inserted` starting at `start`.
TSPoint point_after(TSPoint start, std::string_view inserted) {
  const size_t last_newline = inserted.rfind('\n');
  if (last_newline == std::string_view::npos) {
    return TSPoint{start.row, start.column + static_cast<uint32_t>(inserted.size())};
  }
  uint32_t rows = 0;
  for (char c : inserted) rows += c == '\n' ? 1u : 0u;
  return TSPoint{start.row + rows, static_cast<uint32_t>(inserted.size() - last_newline - 1)};
}

/// The two trees have the same nodes (type, byte range, missing or not) in the same places.
bool same_shape(TSNode a, TSNode b) {
  TSTreeCursor left = ts_tree_cursor_new(a);
  TSTreeCursor right = ts_tree_cursor_new(b);
  bool same = true;
  while (same) {
    const TSNode x = ts_tree_cursor_current_node(&left);
    const TSNode y = ts_tree_cursor_current_node(&right);
    same = ts_node_symbol(x) == ts_node_symbol(y) &&
           ts_node_start_byte(x) == ts_node_start_byte(y) &&
           ts_node_end_byte(x) == ts_node_end_byte(y) &&
           ts_node_is_missing(x) == ts_node_is_missing(y) &&
           ts_node_child_count(x) == ts_node_child_count(y) &&
           ts_tree_cursor_current_field_id(&left) == ts_tree_cursor_current_field_id(&right);
    if (!same) break;
    if (ts_tree_cursor_goto_first_child(&left)) {
      ts_tree_cursor_goto_first_child(&right);
      continue;
    }
    bool more = false;
    while (true) {
      if (ts_tree_cursor_goto_next_sibling(&left)) {
        ts_tree_cursor_goto_next_sibling(&right);
        more = true;
        break;
      }
      if (!ts_tree_cursor_goto_parent(&left)) break;
      ts_tree_cursor_goto_parent(&right);
    }
    if (!more) break;
  }
  ts_tree_cursor_delete(&left);
  ts_tree_cursor_delete(&right);
  return same;
}

}  // namespace

Document::Document(std::string uri, std::string path, int version, std::string text)
    : uri_(std::move(uri)),
      path_(std::move(path)),
      version_(version),
      tree_(syntax::SyntaxTree::parse(std::move(text))),
      lines_(tree_.text()) {}

std::optional<ByteEdit> Document::apply_change(const std::optional<TextRange>& range,
                                               const std::string& text, Encoding encoding) {
  const std::string& old_text = tree_.text();
  if (!range) {
    tree_ = syntax::SyntaxTree::parse(text);
    lines_ = LineIndex(tree_.text());
    return std::nullopt;
  }
  uint32_t begin = lines_.offset(old_text, range->start, encoding);
  uint32_t end = lines_.offset(old_text, range->end, encoding);
  if (end < begin) std::swap(begin, end);
  std::string new_text = old_text.substr(0, begin) + text + old_text.substr(end);
  TSInputEdit edit;
  edit.start_byte = begin;
  edit.old_end_byte = end;
  edit.new_end_byte = begin + static_cast<uint32_t>(text.size());
  edit.start_point = point_of(lines_, old_text, begin);
  edit.old_end_point = point_of(lines_, old_text, end);
  edit.new_end_point = point_after(edit.start_point, text);
  ts_tree_edit(tree_.raw(), &edit);
  syntax::SyntaxTree reparsed = syntax::SyntaxTree::reparse(tree_, new_text);
  // Tree-sitter's error recovery can come out differently when it reuses subtrees of an
  // erroneous tree (found by the `edits` fuzz target, docs/reliability.md): the diagnostics of
  // an edited buffer would then differ from those of the same text opened afresh. So a tree
  // with syntax errors is checked against a full parse, and replaced by it when they differ
  // (when they agree the incremental tree is kept: its reused subtrees key the syntax
  // diagnostics cache).
  if (reparsed.has_errors()) {
    syntax::SyntaxTree full = syntax::SyntaxTree::parse(new_text);
    if (!same_shape(reparsed.root(), full.root())) reparsed = std::move(full);
  }
  tree_ = std::move(reparsed);
  lines_ = LineIndex(tree_.text());
  return ByteEdit{edit.start_byte, edit.old_end_byte, edit.new_end_byte};
}

}  // namespace yagi::lsp
