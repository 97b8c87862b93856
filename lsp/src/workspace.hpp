#pragma once

// The open documents and their analyses (recomputed lazily after any document changes, since
// a change in one buffer can change the program of another that includes it).

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "analysis.hpp"
#include "document.hpp"

namespace yagi::lsp {

class Workspace {
 public:
  Document& open(const std::string& uri, int version, std::string text);
  void close(const std::string& uri);
  /// The open document, or nullptr.
  Document* find(const std::string& uri);
  /// Every open document, in URI order.
  std::vector<const Document*> documents() const;
  /// Call after editing a document.
  void changed() { ++generation_; }
  /// The lint configuration file to use instead of the nearest one (none: the nearest).
  void set_lint_config(std::optional<std::string> path) {
    lint_config_ = std::move(path);
    changed();
  }
  /// Every open document, in URI order.
  std::vector<Document*> documents();

  /// The other open documents whose last analysed program read the file at `path` (they
  /// include it), in URI order.
  std::vector<Document*> dependents(const std::string& path);

  /// The analysis of an open document, current with every open buffer.
  const Analysis& analysis(const Document& document);
  /// Counts changes to any open buffer (analyses are current for one generation).
  uint64_t generation() const { return generation_; }
  /// The text of every open buffer, by path (a snapshot for work on another thread).
  std::map<std::string, std::string> open_texts() const;

 private:
  struct Cached {
    uint64_t generation = 0;
    std::unique_ptr<Analysis> analysis;
  };
  std::map<std::string, std::unique_ptr<Document>> documents_;  // by URI
  std::map<std::string, Cached> cache_;                         // by URI
  uint64_t generation_ = 1;
  std::optional<std::string> lint_config_;
};

}  // namespace yagi::lsp
