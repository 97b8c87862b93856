#pragma once

// Every comment of a file, in document order, with what the formatter needs to know about
// it: whether it runs to the end of its line, and whether it is a `yagi-fmt: off` / `on`
// directive. Comments are extras in the concrete tree and can hang under any node, so they
// are collected from the whole tree once and then placed by position, never by parent.

#include <cstdint>
#include <string_view>
#include <vector>

#include "yagi/syntax/syntax_tree.hpp"

namespace yagi::format {

enum class Directive : uint8_t { kNone, kOff, kOn };

struct Comment {
  uint32_t begin = 0;
  uint32_t end = 0;
  bool line = false;  // `// ...`: nothing can follow it on its line
  Directive directive = Directive::kNone;
};

class CommentTable {
 public:
  CommentTable() = default;
  explicit CommentTable(const syntax::SyntaxTree& tree);

  const std::vector<Comment>& all() const { return comments_; }
  size_t size() const { return comments_.size(); }
  const Comment& operator[](size_t i) const { return comments_[i]; }

  /// Index of the first comment starting at or after `offset` (size() if none).
  size_t first_from(uint32_t offset) const;
  /// True if a comment starts inside [begin, end).
  bool any_within(uint32_t begin, uint32_t end) const;

 private:
  std::vector<Comment> comments_;
};

/// A comment as the formatter prints it: a `//` comment without trailing whitespace (a CR of
/// a CRLF line included); a block comment exactly as written.
std::string_view printed_comment(std::string_view source, const Comment& comment);

}  // namespace yagi::format
