// `.yagi-fmt.toml`: lookup from a directory upwards, keys, and errors with file:line:col.

#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>

#include "yagi/format/config.hpp"

namespace fs = std::filesystem;
using namespace yagi::format;

namespace {

std::string error_of(const std::string& text) {
  try {
    parse_config(text, "cfg.toml");
  } catch (const ConfigError& error) {
    return error.what();
  }
  return "";
}

}  // namespace

TEST_CASE("config: keys and defaults") {
  const Config both = parse_config("indent = 4\nline-width = 80\n", "cfg.toml");
  CHECK(both.indent == 4u);
  CHECK(both.line_width == 80u);
  const Config none = parse_config("# nothing set\n", "cfg.toml");
  CHECK_FALSE(none.indent.has_value());
  CHECK_FALSE(none.line_width.has_value());
}

TEST_CASE("config: mistakes are errors with their position") {
  CHECK(error_of("indnet = 4\n") ==
        "cfg.toml:1:1: unknown key `indnet` (known: indent, line-width)");
  CHECK(error_of("\nindent = 0\n") == "cfg.toml:2:10: `indent` must be an integer from 1 to 16");
  CHECK(error_of("line-width = \"wide\"\n").starts_with("cfg.toml:1:14: `line-width` must be"));
  CHECK(error_of("line-width = 5000\n").find("from 10 to 1000") != std::string::npos);
  CHECK(error_of("indent = = 2\n").starts_with("cfg.toml:1:"));
}

TEST_CASE("config: the nearest file above a directory applies") {
  const fs::path root = fs::temp_directory_path() / "yagi-fmt-config-test";
  fs::remove_all(root);
  fs::create_directories(root / "a" / "b" / "c");
  std::ofstream(root / ".yagi-fmt.toml") << "indent = 3\n";
  std::ofstream(root / "a" / "b" / ".yagi-fmt.toml") << "indent = 5\n";
  CHECK(find_config(root / "a" / "b" / "c") == root / "a" / "b" / ".yagi-fmt.toml");
  CHECK(find_config(root / "a") == root / ".yagi-fmt.toml");
  CHECK(read_config(*find_config(root / "a" / "b" / "c")).indent == 5u);
  CHECK_THROWS_AS(read_config(root / "missing.toml"), ConfigError);
  fs::remove_all(root);
}
