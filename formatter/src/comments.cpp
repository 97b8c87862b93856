#include "comments.hpp"

#include <algorithm>

#include "grammar.hpp"

namespace yagi::format {

namespace {

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\f' || c == '\r' || c == '\v'; }

std::string_view trim(std::string_view text) {
  while (!text.empty() && is_blank(text.front())) text.remove_prefix(1);
  while (!text.empty() && is_blank(text.back())) text.remove_suffix(1);
  return text;
}

/// `// yagi-fmt: off` and `// yagi-fmt: on`, with any spacing around the words.
Directive directive_of(std::string_view text) {
  if (text.substr(0, 2) != "//") {
    return Directive::kNone;
  }
  std::string_view rest = trim(text.substr(2));
  constexpr std::string_view kPrefix = "yagi-fmt:";
  if (rest.substr(0, kPrefix.size()) != kPrefix) {
    return Directive::kNone;
  }
  rest = trim(rest.substr(kPrefix.size()));
  if (rest == "off") return Directive::kOff;
  if (rest == "on") return Directive::kOn;
  return Directive::kNone;
}

}  // namespace

CommentTable::CommentTable(const syntax::SyntaxTree& tree) {
  const TSSymbol comment = Grammar::get().comment;
  const std::string_view source = tree.text();
  TSTreeCursor cursor = ts_tree_cursor_new(tree.root());
  // Iterative pre-order walk: document order, and no recursion on deep trees.
  bool more = true;
  while (more) {
    const TSNode node = ts_tree_cursor_current_node(&cursor);
    if (ts_node_symbol(node) == comment) {
      Comment c;
      c.begin = ts_node_start_byte(node);
      c.end = ts_node_end_byte(node);
      const std::string_view text = source.substr(c.begin, c.end - c.begin);
      c.line = text.substr(0, 2) == "//";
      c.directive = directive_of(text);
      comments_.push_back(c);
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
  // Pre-order is document order for a well-formed tree; sorting guards against an error tree
  // whose extras hang in surprising places.
  std::sort(comments_.begin(), comments_.end(),
            [](const Comment& a, const Comment& b) { return a.begin < b.begin; });
}

size_t CommentTable::first_from(uint32_t offset) const {
  const auto it = std::lower_bound(comments_.begin(), comments_.end(), offset,
                                   [](const Comment& c, uint32_t at) { return c.begin < at; });
  return static_cast<size_t>(it - comments_.begin());
}

bool CommentTable::any_within(uint32_t begin, uint32_t end) const {
  const size_t i = first_from(begin);
  return i < comments_.size() && comments_[i].begin < end;
}

std::string_view printed_comment(std::string_view source, const Comment& comment) {
  std::string_view text = source.substr(comment.begin, comment.end - comment.begin);
  if (comment.line) {
    while (!text.empty() && is_blank(text.back())) text.remove_suffix(1);
  }
  return text;
}

}  // namespace yagi::format
