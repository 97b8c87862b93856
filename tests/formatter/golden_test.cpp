// Golden files: tests/fixtures/format/**/NAME.y formats to NAME.expected.y, and the expected
// text is a fixed point. Options come from the nearest .yagi-fmt.toml, as for the command;
// files under a `tolerate` directory are formatted with tolerate_errors.

#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>

#include "test_support.hpp"
#include "yagi/format/config.hpp"
#include "yagi/format/unified_diff.hpp"

namespace fs = std::filesystem;
using namespace yagi::format;

namespace {

struct Golden {
  fs::path input;
  fs::path expected;
};

std::vector<Golden> goldens() {
  std::vector<Golden> out;
  const fs::path root = fs::path(YAGI_SOURCE_DIR) / "tests/fixtures/format";
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    const std::string name = entry.path().filename().string();
    if (!entry.is_regular_file() || !name.ends_with(".y") || name.ends_with(".expected.y")) {
      continue;
    }
    fs::path expected = entry.path();
    expected.replace_extension(".expected.y");
    out.push_back({entry.path(), expected});
  }
  std::sort(out.begin(), out.end(),
            [](const Golden& a, const Golden& b) { return a.input < b.input; });
  return out;
}

FormatOptions options_for(const fs::path& input) {
  FormatOptions options;
  if (const auto config = find_config(input.parent_path())) {
    const Config c = read_config(*config);
    if (c.indent) options.indent = *c.indent;
    if (c.line_width) options.line_width = *c.line_width;
  }
  options.tolerate_errors = input.parent_path().filename() == "tolerate";
  return options;
}

}  // namespace

TEST_CASE("golden files: every input formats to its expected text") {
  const std::vector<Golden> files = goldens();
  REQUIRE(files.size() >= 12);
  for (const Golden& golden : files) {
    CAPTURE(golden.input.string());
    REQUIRE_MESSAGE(fs::exists(golden.expected), "no " << golden.expected.string());
    const FormatOptions options = options_for(golden.input);
    const std::string expected = test::slurp(golden.expected);
    const std::string actual = test::formatted(test::slurp(golden.input), options);
    CHECK_MESSAGE(actual == expected, unified_diff(expected, actual, "expected", "formatted"));
    // The expected text is formatted already: formatting it changes nothing.
    const FormatResult again = format_text(expected, options);
    CHECK(again.status == Status::kFormatted);
    CHECK_MESSAGE(again.edits.empty(), unified_diff(expected, again.text, "expected", "again"));
  }
}

TEST_CASE("golden files: the messy file keeps every comment and comes out clean") {
  const fs::path root = fs::path(YAGI_SOURCE_DIR) / "tests/fixtures/format";
  const std::string messy = test::slurp(root / "messy.y");
  const std::string clean = test::formatted(messy);
  CHECK(test::comments_of(clean) == test::comments_of(messy));
  CHECK(test::comments_of(messy).size() >= 30);
  // Clean: no line ends in a space, no tab, no two blank lines in a row, one line break at
  // the end.
  CHECK(clean.find(" \n") == std::string::npos);
  CHECK(clean.find('\t') == std::string::npos);
  CHECK(clean.find("\n\n\n") == std::string::npos);
  CHECK(clean.ends_with("\n"));
  CHECK_FALSE(clean.ends_with("\n\n"));
}
