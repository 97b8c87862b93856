#pragma once

// The server's settings: `initializationOptions` at `initialize`, then
// `workspace/didChangeConfiguration` (`params.settings.yagi`, or `params.settings`), in one
// shape (docs/lsp.md, "Settings"). A key that is present replaces the current value; a key
// that is absent keeps it. A key of the wrong type is ignored and reported as a problem.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace yagi::lsp {

struct RunSettings {
  std::string backend;            // "" = the server's default backend
  std::optional<int64_t> seed;    // none: a fresh seed per run
  std::string choice = "random";  // "random" | "first"

  bool operator==(const RunSettings&) const = default;
};

struct Settings {
  /// `lint.configPath`: a yagi-lint.toml / yagi.toml used instead of the nearest one.
  std::optional<std::string> lint_config_path;
  /// `inlayHints.enabled`.
  bool inlay_hints = true;
  /// `run`: the defaults of yagi.run.
  RunSettings run;
  /// `workspaceTrusted`: when false, yagi.run is refused.
  bool workspace_trusted = true;

  bool operator==(const Settings&) const = default;
};

struct SettingsUpdate {
  Settings settings;
  /// One line per ignored key ("`inlayHints.enabled` must be a boolean").
  std::vector<std::string> problems;
};

/// `current` with the keys of `options` (an object in the initializationOptions shape)
/// applied. Anything that is not an object leaves `current` as it is.
SettingsUpdate parse_settings(const nlohmann::json& options, const Settings& current);

/// The settings object of a didChangeConfiguration notification's params: `settings.yagi`
/// when present, else `settings`; null when there is none.
nlohmann::json configuration_section(const nlohmann::json& params);

}  // namespace yagi::lsp
