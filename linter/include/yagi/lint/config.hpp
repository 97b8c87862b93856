#pragma once

// Linter configuration: a `yagi-lint.toml` (or the `[lint]` table of a shared `yagi.toml`),
// found from a file's directory upwards. docs/linting.md describes every key.
//
// Precedence for one rule, strongest first: its entry in `[severity]`; `ignore`; `select` /
// `extend-select`; its default level. Core errors (E-codes) cannot be turned off.

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "yagi/lint/rule.hpp"

namespace yagi::lint {

/// A configuration that cannot be used; what() is "file:line:col: message".
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct PerFileIgnore {
  std::string pattern;             // glob, relative to the configuration's directory
  std::vector<std::string> codes;  // resolved rule codes
};

struct LintConfig {
  /// The file this came from ("" for the built-in defaults).
  std::string path;
  /// Globs (exclude, per-file-ignores) are relative to this directory.
  std::string base_dir;

  /// Selectors: "ALL", a code ("L101"), a name ("unused-action") or a code prefix ("L1").
  std::optional<std::vector<std::string>> select;
  std::vector<std::string> extend_select;
  std::vector<std::string> ignore;
  /// Per-rule levels by code, from `[severity]`.
  std::map<std::string, Level> levels;
  std::vector<PerFileIgnore> per_file_ignores;
  /// Globs of files and directories not linted when a directory is searched (and, with
  /// --force-exclude, not even when named explicitly).
  std::vector<std::string> exclude;
  RuleOptions options;

  /// The effective level of a rule or of the core warning W001.
  Level level(std::string_view code, Level default_level) const;
  /// Whether `per-file-ignores` turns `code` off in the file at `path`.
  bool ignored_in_file(std::string_view code, const std::string& path) const;
  /// Whether `path` matches an `exclude` glob.
  bool excluded(const std::string& path) const;
};

/// Parses configuration text; `path` names it in errors and sets base_dir. `table` is the
/// dotted key of the linter's table ("" for the whole document, "lint" in yagi.toml).
LintConfig parse_config(std::string_view text, const std::string& path,
                        std::string_view table = "");

/// Reads and parses a configuration file (yagi.toml: its `[lint]` table).
LintConfig load_config(const std::string& path);

/// The nearest `yagi-lint.toml`, or `yagi.toml` with a `[lint]` table, in `directory` or
/// one of its parents.
std::optional<std::string> find_config(const std::string& directory);

/// Validates a selector; the rule codes it stands for (W001 included where it matches).
/// Throws ConfigError (with `where` as prefix) for unknown selectors and for core errors.
std::vector<std::string> resolve_selector(std::string_view selector, const std::string& where);

}  // namespace yagi::lint
