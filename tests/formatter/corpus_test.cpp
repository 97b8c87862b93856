// Over every YAGI file of the repository (samples, every fixture, the grammar's test files):
// formatting is idempotent, keeps the AST and every comment (checked here independently of the
// formatter's built-in checks), and the shipped samples are formatted already.

#include <doctest/doctest.h>

#include <filesystem>

#include "comparable_ast.hpp"
#include "test_support.hpp"
#include "yagi/ast/equal.hpp"
#include "yagi/format/unified_diff.hpp"

namespace fs = std::filesystem;
using namespace yagi;
using namespace yagi::format;

namespace {

std::string describe(const FormatResult& result) {
  std::string out;
  for (const Diagnostic& d : result.diagnostics.all()) out += d.code + ": " + d.message + "\n";
  return out;
}

void check_preserved(const std::string& before, const std::string& after) {
  const auto mismatch = ast::first_difference(test_common::comparable_ast(before),
                                              test_common::comparable_ast(after));
  CHECK_MESSAGE(!mismatch, (mismatch ? mismatch->what : std::string()));
  CHECK(test::comments_of(before) == test::comments_of(after));
}

}  // namespace

TEST_CASE("corpus: formatting is idempotent and keeps the AST and the comments") {
  const std::vector<fs::path> files = test::corpus();
  REQUIRE(files.size() >= 40);
  size_t clean = 0;
  size_t broken = 0;
  for (const fs::path& file : files) {
    CAPTURE(file.string());
    const std::string text = test::slurp(file);
    if (test::parses_cleanly(text)) {
      ++clean;
      const FormatResult once = format_text(text, {});
      REQUIRE_MESSAGE(once.status == Status::kFormatted, describe(once));
      check_preserved(text, once.text);
      const FormatResult twice = format_text(once.text, {});
      REQUIRE(twice.status == Status::kFormatted);
      CHECK_MESSAGE(twice.text == once.text, unified_diff(once.text, twice.text, "once", "twice"));
      CHECK(twice.edits.empty());
    } else {
      ++broken;
      CHECK(format_text(text, {}).status == Status::kSyntaxErrors);
      FormatOptions tolerant;
      tolerant.tolerate_errors = true;
      const FormatResult once = format_text(text, tolerant);
      REQUIRE_MESSAGE(once.status == Status::kFormatted, describe(once));
      CHECK(test::comments_of(text) == test::comments_of(once.text));
      const FormatResult twice = format_text(once.text, tolerant);
      REQUIRE(twice.status == Status::kFormatted);
      CHECK_MESSAGE(twice.text == once.text, unified_diff(once.text, twice.text, "once", "twice"));
    }
  }
  // Both kinds must really be in the corpus, or the test proves less than it says.
  CHECK(clean >= 30);
  CHECK(broken >= 10);
}

TEST_CASE("corpus: the shipped samples are formatted") {
  size_t samples = 0;
  for (const fs::path& file : test::corpus()) {
    if (file.string().find("/samples/") == std::string::npos) continue;
    ++samples;
    CAPTURE(file.string());
    const std::string text = test::slurp(file);
    const FormatResult result = format_text(text, {});
    REQUIRE(result.status == Status::kFormatted);
    CHECK_MESSAGE(result.edits.empty(), unified_diff(text, result.text, "sample", "formatted"));
  }
  CHECK(samples >= 6);
}

TEST_CASE("corpus: other widths and indentations are idempotent too") {
  for (const uint32_t width : {40u, 60u}) {
    for (const uint32_t indent : {1u, 4u}) {
      FormatOptions options;
      options.line_width = width;
      options.indent = indent;
      for (const fs::path& file : test::corpus()) {
        const std::string text = test::slurp(file);
        if (!test::parses_cleanly(text)) continue;
        CAPTURE(file.string());
        CAPTURE(width);
        CAPTURE(indent);
        const std::string once = test::formatted(text, options);
        check_preserved(text, once);
        const std::string twice = test::formatted(once, options);
        CHECK_MESSAGE(twice == once, unified_diff(once, twice, "once", "twice"));
      }
    }
  }
}
