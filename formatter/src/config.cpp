// `.yagi-fmt.toml` lookup and parsing, with toml++ (Debian's libtomlplusplus-dev).

#include "yagi/format/config.hpp"

#include <toml++/toml.h>
#include <fstream>
#include <sstream>

namespace yagi::format {

namespace {

std::string at(const std::string& name, const toml::source_region& where) {
  return name + ":" + std::to_string(where.begin.line) + ":" + std::to_string(where.begin.column);
}

uint32_t bounded(const toml::node& value, const std::string& name, std::string_view key,
                 uint32_t low, uint32_t high) {
  const std::optional<int64_t> number = value.value_exact<int64_t>();
  if (!number || *number < low || *number > high) {
    throw ConfigError(at(name, value.source()) + ": `" + std::string(key) +
                      "` must be an integer from " + std::to_string(low) + " to " +
                      std::to_string(high));
  }
  return static_cast<uint32_t>(*number);
}

}  // namespace

std::optional<std::filesystem::path> find_config(const std::filesystem::path& directory) {
  std::error_code error;
  std::filesystem::path dir = std::filesystem::absolute(directory, error);
  if (error) {
    return std::nullopt;
  }
  while (true) {
    const std::filesystem::path candidate = dir / kConfigFileName;
    if (std::filesystem::is_regular_file(candidate, error)) {
      return candidate;
    }
    if (!dir.has_parent_path() || dir.parent_path() == dir) {
      return std::nullopt;
    }
    dir = dir.parent_path();
  }
}

Config parse_config(const std::string& text, const std::string& name) {
  toml::table table;
  try {
    table = toml::parse(text, name);
  } catch (const toml::parse_error& error) {
    throw ConfigError(at(name, error.source()) + ": " + std::string(error.description()));
  }
  Config config;
  for (const auto& [key, value] : table) {
    if (key == "indent") {
      config.indent = bounded(value, name, key.str(), kMinIndent, kMaxIndent);
    } else if (key == "line-width") {
      config.line_width = bounded(value, name, key.str(), kMinLineWidth, kMaxLineWidth);
    } else {
      const toml::source_region& where = key.source();
      throw ConfigError(at(name, where) + ": unknown key `" + std::string(key.str()) +
                        "` (known: indent, line-width)");
    }
  }
  return config;
}

Config read_config(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    throw ConfigError(file.string() + ": cannot read the configuration file");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return parse_config(text.str(), file.string());
}

}  // namespace yagi::format
