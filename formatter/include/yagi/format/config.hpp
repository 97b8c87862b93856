#pragma once

// Formatter configuration files (docs/formatting.md, "Configuration"): `.yagi-fmt.toml`,
// looked up from a file's directory upwards; the nearest one applies, alone (files are not
// merged). Keys: `indent` (spaces per level, 1-16) and `line-width` (10-1000). Unknown keys
// and bad values are errors, so that a typo never silently changes nothing.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>

namespace yagi::format {

inline constexpr const char* kConfigFileName = ".yagi-fmt.toml";
inline constexpr uint32_t kMinIndent = 1;
inline constexpr uint32_t kMaxIndent = 16;
inline constexpr uint32_t kMinLineWidth = 10;
inline constexpr uint32_t kMaxLineWidth = 1000;

/// What a configuration file sets; unset keys keep the defaults (or the command line's).
struct Config {
  std::optional<uint32_t> indent;
  std::optional<uint32_t> line_width;
};

/// A configuration file that cannot be used; what() is "path:line:col: message".
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The nearest `.yagi-fmt.toml` in `directory` or one of its parents.
std::optional<std::filesystem::path> find_config(const std::filesystem::path& directory);

/// Reads a configuration file. Throws ConfigError.
Config read_config(const std::filesystem::path& file);

/// Parses configuration text; `name` is used in messages. Throws ConfigError.
Config parse_config(const std::string& text, const std::string& name);

}  // namespace yagi::format
