#pragma once

// A matcher for the common `.gitignore` syntax, used by the workspace scan: blank lines and
// `#` comments, `!` negation, a trailing `/` for directories only, patterns with a `/` at the
// start or in the middle anchored to the `.gitignore`'s directory (others match a name at any
// depth), `*` and `?` (never across `/`), `[...]` classes, and `**` as a whole path segment
// (`**/x`, `x/**`, `a/**/b`). A `\` escapes the next character. Within one file the last
// matching pattern decides; deeper `.gitignore` files override shallower ones
// (IgnoreStack). Not supported: `core.excludesFile` and `.git/info/exclude`.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "yagi/lint/glob.hpp"

namespace yagi::lsp {

/// The patterns are the linter's globs (`yagi/lint/glob.hpp`).
using lint::glob_match;

/// The rules of one `.gitignore` file.
class IgnoreRules {
 public:
  IgnoreRules() = default;
  /// Parses the text of a `.gitignore` file.
  explicit IgnoreRules(std::string_view text);

  /// The verdict of the last matching rule for `relative` (the path relative to the
  /// `.gitignore`'s directory, `/`-separated, no leading `/`): true = ignored, false =
  /// re-included by a `!` rule; nullopt when no rule matches.
  std::optional<bool> match(std::string_view relative, bool is_directory) const;

  bool empty() const { return rules_.empty(); }

 private:
  struct Rule {
    std::string pattern;
    bool negated = false;
    bool directory_only = false;
    bool anchored = false;  // matched against the whole relative path, else against the name
  };
  std::vector<Rule> rules_;
};

/// The `.gitignore` files from a root down to the directory being walked.
class IgnoreStack {
 public:
  /// Adds the rules of the `.gitignore` in `directory` (relative to the root, "" for the
  /// root itself).
  void push(std::string directory, IgnoreRules rules);
  /// Removes the rules pushed for the directory walked last.
  void pop();
  /// `relative` (to the root) is ignored by the deepest `.gitignore` with a matching rule.
  bool ignored(std::string_view relative, bool is_directory) const;

 private:
  struct Level {
    std::string directory;
    IgnoreRules rules;
  };
  std::vector<Level> levels_;
};

}  // namespace yagi::lsp
