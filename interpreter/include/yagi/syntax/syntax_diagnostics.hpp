#pragma once

// Syntax errors people understand: one diagnostic per error region, derived from ERROR and
// MISSING nodes, `missing_closer` nodes and unterminated strings/comments, worded from the
// surrounding context ("`while` at 3:5 is not closed: expected `end while`").

#include "yagi/diagnostics/diagnostic.hpp"
#include "yagi/source/source.hpp"
#include "yagi/syntax/syntax_tree.hpp"

#include <unordered_map>
#include <vector>

#include "yagi/diagnostics/codes.hpp"

namespace yagi::syntax {

/// What one walk learnt about the top-level items without syntax errors, for the next walk of
/// an incrementally re-parsed tree (the language server's documents): an item tree-sitter
/// reused is a subtree it kept, so its findings (an empty block, an unterminated string) are
/// the same, moved to where the item now starts. Subtrees are keyed by address; the cache holds
/// a copy of the tree it read them from, so no keyed subtree is freed and no address reused
/// while the key is known.
class SyntaxDiagnosticsCache {
 public:
  SyntaxDiagnosticsCache() = default;
  SyntaxDiagnosticsCache(const SyntaxDiagnosticsCache&) = delete;
  SyntaxDiagnosticsCache& operator=(const SyntaxDiagnosticsCache&) = delete;
  ~SyntaxDiagnosticsCache();

  /// A finding of an item, its ranges relative to the item's start.
  struct LocalFinding {
    Code code;
    ByteRange range;
    ByteRange region;
    std::string message;
  };
  using Items = std::unordered_map<const void*, std::vector<LocalFinding>>;

  /// The items of the last walk; replaced by the next one (which keeps `tree` alive).
  const Items& items() const { return items_; }
  void replace(Items items, const TSTree* tree);
  /// Top-level items reused from the cache by the last walk (for tests).
  size_t reused = 0;

 private:
  Items items_;
  TSTree* tree_ = nullptr;
};

/// Appends the syntax diagnostics of `tree` (parsed from `source.text`) to `out`, in document
/// order. Adds nothing for a tree without syntax errors. With a cache, the top-level items
/// the previous walk saw unchanged are not walked again (the result is the same).
void syntax_diagnostics(const SyntaxTree& tree, const SourceFile& source, DiagnosticList& out,
                        SyntaxDiagnosticsCache* cache = nullptr);

}  // namespace yagi::syntax
