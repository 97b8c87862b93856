// Doc comments (spec 1): the consecutive `//` lines directly above a declaration.
//
// Comments are taken from the tree rather than by scanning the text, so `//` inside a string
// or a block comment is never mistaken for one. They are collected from the whole tree, not
// only from the program's children, because a comment can end up inside the node before it
// (e.g. before the zero-width `missing_closer` of an unclosed construct).
//
// A line belongs to the doc comment when it is a `//` comment, is the first token on its line
// (an end-of-line comment after code documents that code, not what follows), and only
// whitespace with exactly one line break separates it from the next doc line or from the
// declaration. So a blank line, a block comment or code ends the doc comment.

#include <algorithm>

#include "lower_context.hpp"

namespace yagi::syntax::lowering {

namespace {

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\f' || c == '\r'; }

std::vector<ByteRange> collect_comments(TSNode root) {
  std::vector<ByteRange> out;
  TSTreeCursor cursor = ts_tree_cursor_new(root);
  // An iterative pre-order walk: document order, and no recursion on deep trees.
  bool more = true;
  while (more) {
    const TSNode node = ts_tree_cursor_current_node(&cursor);
    if (kind_of(node) == NodeKind::kComment) {
      out.push_back({ts_node_start_byte(node), ts_node_end_byte(node)});
    }
    if (ts_tree_cursor_goto_first_child(&cursor)) {
      continue;
    }
    while (!ts_tree_cursor_goto_next_sibling(&cursor)) {
      if (!ts_tree_cursor_goto_parent(&cursor)) {
        more = false;
        break;
      }
    }
  }
  ts_tree_cursor_delete(&cursor);
  return out;
}

}  // namespace

DocComments::DocComments(const SyntaxTree& tree)
    : text_(tree.text()), comments_(collect_comments(tree.root())) {}

bool DocComments::is_doc_line(ByteRange comment, uint32_t next_start) const {
  if (comment.end > next_start || next_start > text_.size() || comment.begin >= comment.end) {
    return false;
  }
  if (text_.substr(comment.begin, 2) != "//") {
    return false;
  }
  const std::string_view gap = text_.substr(comment.end, next_start - comment.end);
  const bool one_line_break =
      std::count(gap.begin(), gap.end(), '\n') == 1 &&
      std::all_of(gap.begin(), gap.end(), [](char c) { return c == '\n' || is_blank(c); });
  if (!one_line_break) {
    return false;
  }
  uint32_t at = comment.begin;
  while (at > 0 && is_blank(text_[at - 1])) {
    --at;
  }
  return at == 0 || text_[at - 1] == '\n';
}

std::string DocComments::above(uint32_t start) const {
  // The last comment that starts before the declaration.
  auto it = std::lower_bound(comments_.begin(), comments_.end(), start,
                             [](const ByteRange& c, uint32_t at) { return c.begin < at; });
  std::vector<std::string_view> lines;
  uint32_t next_start = start;
  while (it != comments_.begin()) {
    --it;
    if (!is_doc_line(*it, next_start)) {
      break;
    }
    std::string_view line = text_.substr(it->begin + 2, it->end - it->begin - 2);
    if (!line.empty() && line.front() == ' ') {
      line.remove_prefix(1);
    }
    if (!line.empty() && line.back() == '\r') {
      line.remove_suffix(1);
    }
    lines.push_back(line);
    next_start = it->begin;
  }
  std::string doc;
  for (auto line = lines.rbegin(); line != lines.rend(); ++line) {
    if (line != lines.rbegin()) {
      doc += '\n';
    }
    doc += *line;
  }
  return doc;
}

}  // namespace yagi::syntax::lowering
