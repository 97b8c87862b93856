#pragma once

// One open text document: its text, version and concrete syntax tree. Incremental changes
// edit the text and the tree (ts_tree_edit + SyntaxTree::reparse with the old tree); a tree
// with syntax errors is checked against a full parse and replaced by it when they differ, so
// the tree always equals a full parse of the text.

#include <optional>
#include <string>

#include "yagi/source/line_index.hpp"
#include "yagi/syntax/syntax_diagnostics.hpp"
#include "yagi/syntax/syntax_tree.hpp"

namespace yagi::lsp {

struct TextRange {
  Position start;
  Position end;
};

/// An edit of a document's bytes: [begin, old_end) became [begin, new_end).
struct ByteEdit {
  uint32_t begin = 0;
  uint32_t old_end = 0;
  uint32_t new_end = 0;
};

class Document {
 public:
  Document(std::string uri, std::string path, int version, std::string text);

  /// Replaces `range` (or everything when it is absent) with `text`; positions are in
  /// `encoding` units. Returns the edit in bytes, or nullopt when the whole text was replaced.
  std::optional<ByteEdit> apply_change(const std::optional<TextRange>& range,
                                       const std::string& text, Encoding encoding);

  const std::string& uri() const { return uri_; }
  const std::string& path() const { return path_; }
  int version() const { return version_; }
  void set_version(int version) { version_ = version; }
  const std::string& text() const { return tree_.text(); }
  const LineIndex& lines() const { return lines_; }
  const syntax::SyntaxTree& tree() const { return tree_; }
  /// Carries the syntax diagnostics of unchanged items from one version to the next.
  syntax::SyntaxDiagnosticsCache& syntax_cache() const { return syntax_cache_; }

 private:
  std::string uri_;
  std::string path_;
  int version_;
  syntax::SyntaxTree tree_;
  LineIndex lines_;
  mutable syntax::SyntaxDiagnosticsCache syntax_cache_;
};

}  // namespace yagi::lsp
