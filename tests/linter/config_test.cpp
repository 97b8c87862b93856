// Configuration: parsing, error positions, precedence, per-file ignores, discovery.

#include <doctest/doctest.h>

#include <algorithm>
#include <fstream>

#include "support.hpp"
#include "yagi/lint/registry.hpp"

namespace yagi::lint::test {

namespace {

std::string error_of(const std::string& text) {
  try {
    parse_config(text, "/p/yagi-lint.toml");
  } catch (const ConfigError& error) {
    return error.what();
  }
  return "";
}

Level level(const LintConfig& config, std::string_view code) {
  return config.level(code, find_rule(code)->info().default_level);
}

}  // namespace

TEST_CASE("defaults: every rule at its default level") {
  const LintConfig config;
  for (const Rule* rule : all_rules()) {
    CHECK(level(config, rule->info().code) == rule->info().default_level);
  }
}

TEST_CASE("select, extend-select, ignore and severity, with precedence") {
  const LintConfig config = parse_config(R"(
select = ["L1", "unused-action"]
extend-select = ["L501"]
ignore = ["L105"]

[severity]
L101 = "error"
L105 = "info"
L305 = "warning"
)",
                                         "/p/yagi-lint.toml");
  CHECK(level(config, "L101") == Level::kError);    // severity beats the default
  CHECK(level(config, "L102") == Level::kWarning);  // selected by prefix
  CHECK(level(config, "L105") == Level::kInfo);     // severity beats ignore
  CHECK(level(config, "L302") == Level::kWarning);  // selected by name
  CHECK(level(config, "L501") == Level::kWarning);  // extend-select
  CHECK(level(config, "L305") == Level::kWarning);  // severity enables
  CHECK(level(config, "L301") == Level::kOff);      // not selected
  CHECK(config.level("W001", Level::kWarning) == Level::kOff);
}

TEST_CASE("configuration errors carry file:line:col") {
  CHECK(error_of("select = [\"L1\", \"nope\"]\n") ==
        "/p/yagi-lint.toml:1:17: unknown rule nope (a code such as L101, a name such as "
        "unused-action, a prefix such as L1, or ALL)");
  CHECK(error_of("\n\ncolour = 1\n").rfind("/p/yagi-lint.toml:3:1: unknown key colour", 0) == 0);
  CHECK(error_of("[severity]\nL101 = \"loud\"\n").rfind("/p/yagi-lint.toml:2:8: the level", 0) ==
        0);
  CHECK(error_of("ignore = [\"E020\"]\n").find("errors cannot be configured") != std::string::npos);
  CHECK(error_of("select = [\n").rfind("/p/yagi-lint.toml:", 0) == 0);
  CHECK(error_of("[options]\nmax-expansion = 0\n").rfind("/p/yagi-lint.toml:2:17:", 0) == 0);
  CHECK(error_of("[per-file-ignores]\n\"a.y\" = [\"L1\", 3]\n").find("only strings") !=
        std::string::npos);
}

TEST_CASE("per-file ignores and excludes match globs relative to the configuration") {
  const LintConfig config = parse_config(R"(
exclude = ["generated/**", "*.gen.y"]
[per-file-ignores]
"lib/*.y" = ["unused-action", "L3"]
"old.y" = ["L501"]
)",
                                         "/p/yagi-lint.toml");
  CHECK(config.ignored_in_file("L302", "/p/lib/x.y"));
  CHECK(config.ignored_in_file("L305", "/p/lib/x.y"));
  CHECK_FALSE(config.ignored_in_file("L302", "/p/lib/sub/x.y"));
  CHECK(config.ignored_in_file("L501", "/p/deep/er/old.y"));
  CHECK_FALSE(config.ignored_in_file("L501", "/p/new.y"));
  CHECK(config.excluded("/p/generated/a/b.y"));
  CHECK(config.excluded("/p/generated"));
  CHECK(config.excluded("/p/x/y.gen.y"));
  CHECK_FALSE(config.excluded("/p/src/y.y"));
}

TEST_CASE("discovery: nearest yagi-lint.toml upwards, or yagi.toml with a [lint] table") {
  const fs::path root = scratch_directory("config");
  fs::create_directories(root / "a" / "b" / "c");
  std::ofstream(root / "yagi-lint.toml") << "ignore = [\"L301\"]\n";
  std::ofstream(root / "a" / "b" / "yagi.toml") << "[format]\nwidth = 100\n";
  CHECK(find_config((root / "a" / "b" / "c").string()) == (root / "yagi-lint.toml").string());
  std::ofstream(root / "a" / "b" / "yagi.toml")
      << "[format]\nwidth = 100\n[lint]\nignore = [\"L302\"]\n";
  const auto found = find_config((root / "a" / "b" / "c").string());
  REQUIRE(found);
  CHECK(*found == (root / "a" / "b" / "yagi.toml").string());
  const LintConfig shared = load_config(*found);
  CHECK(level(shared, "L302") == Level::kOff);
  CHECK(level(shared, "L301") == Level::kWarning);
  fs::remove_all(root);
}

TEST_CASE("max-expansion reaches the rule") {
  LintConfig config = parse_config("[options]\nmax-expansion = 2\n", "/p/yagi-lint.toml");
  const auto linted = lint_text("fluent f[{\"a\", \"b\", \"c\"}];\nf += {<_>};\nf;\n", config);
  const auto found = codes(linted.result);
  CHECK(std::count(found.begin(), found.end(), "L103") == 1);
}

}  // namespace yagi::lint::test

#include "yagi/lint/glob.hpp"

namespace yagi::lint::test {

TEST_CASE("glob patterns") {
  CHECK(glob_match("*.y", "a.y"));
  CHECK_FALSE(glob_match("*.y", "dir/a.y"));
  CHECK(glob_match("**/*.y", "a.y"));
  CHECK(glob_match("**/*.y", "dir/sub/a.y"));
  CHECK(glob_match("dir/**", "dir/sub/a.y"));
  CHECK_FALSE(glob_match("dir/**", "other/a.y"));
  CHECK(glob_match("a?c.y", "abc.y"));
  CHECK_FALSE(glob_match("a?c.y", "a/c.y"));
  CHECK(glob_match("[a-c]x.y", "bx.y"));
  CHECK_FALSE(glob_match("[!a-c]x.y", "bx.y"));
  CHECK(glob_match("[x", "[x"));   // an unclosed class is literal
  CHECK(glob_match("***", "ab"));  // not a whole segment: one `*`, as in .gitignore
  CHECK_FALSE(glob_match("***", "a/b"));
  CHECK(glob_match("a\\*", "a*"));  // an escaped star is literal
  CHECK_FALSE(glob_match("a\\*", "ab"));
  CHECK_FALSE(glob_match("", "a"));
}

}  // namespace yagi::lint::test
