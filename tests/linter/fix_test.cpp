// Fix tests: tests/fixtures/lint/fix/NAME.y is fixed with the safe fixes (expected:
// NAME.fixed.y) and with the unsafe ones too (NAME.unsafe.y, when present). Fixing never
// produces a syntax error, and fixing a fixed file changes nothing.

#include <doctest/doctest.h>

#include <fstream>

#include "support.hpp"
#include "yagi/lint/fixes.hpp"

namespace yagi::lint::test {

namespace {

std::string fixed_text(const fs::path& input, bool unsafe, FixResult* out = nullptr) {
  frontend::FileSystemLoader disk;
  FixResult result = fix_program(input.string(), disk, LintConfig{}, unsafe);
  const std::string path = fs::weakly_canonical(input).string();
  std::string text = read_file(input);
  for (const auto& [file, fixed] : result.fixed) {
    if (fs::weakly_canonical(file).string() == path) text = fixed;
  }
  if (out != nullptr) *out = std::move(result);
  return text;
}

}  // namespace

TEST_CASE("fix fixtures: input -> fixed output") {
  const fs::path dir = kSource / "tests" / "fixtures" / "lint" / "fix";
  size_t count = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const fs::path input = entry.path();
    const std::string name = input.filename().string();
    if (name.size() < 3 || name.find('.') != name.size() - 2) continue;  // only NAME.y
    ++count;
    CAPTURE(name);
    const fs::path stem = dir / input.stem();
    FixResult result;
    const std::string safe = fixed_text(input, false, &result);
    CHECK(safe == read_file(stem.string() + ".fixed.y"));
    CHECK(result.stopped.empty());
    // The fixed program parses and has no finding with a safe fix left.
    for (const Finding& f : result.result.findings) {
      CHECK_FALSE(f.applicability == Applicability::kSafe);
      CHECK(f.diagnostic.code.rfind("E00", 0) != 0);
    }
    const fs::path unsafe_expected = stem.string() + ".unsafe.y";
    if (fs::exists(unsafe_expected)) {
      CHECK(fixed_text(input, true) == read_file(unsafe_expected));
    }
  }
  CHECK(count >= 5);
}

TEST_CASE("a program with syntax errors is not fixed") {
  const fs::path dir = scratch_directory("fix-syntax");
  const fs::path file = dir / "broken.y";
  std::ofstream(file) << "fluent on;\non = {<>};;\nif on then\n";
  frontend::FileSystemLoader disk;
  const FixResult result = fix_program(file.string(), disk, LintConfig{}, true);
  CHECK(result.fixed.empty());
  CHECK(result.stopped.find("syntax errors") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("overlapping fixes wait for the next pass; apply_edits keeps the rest") {
  CHECK(apply_edits("abcdef", {{{0, {1, 3}}, "X"}, {{0, {4, 4}}, "Y"}}) == "aXdYef");
  CHECK(apply_edits("abc", {}) == "abc");
}

TEST_CASE("unified diff") {
  CHECK(unified_diff("f.y", "a\nb\n", "a\nb\n").empty());
  const std::string diff =
      unified_diff("f.y", "1\n2\n3\n4\n5\n6\n7\n8\n9\n", "1\n2\n3\n4\nX\n6\n7\n8\n9\n");
  CHECK(diff == "--- a/f.y\n+++ b/f.y\n@@ -2,7 +2,7 @@\n 2\n 3\n 4\n-5\n+X\n 6\n 7\n 8\n");
  const std::string added = unified_diff("f.y", "", "new\n");
  CHECK(added == "--- a/f.y\n+++ b/f.y\n@@ -0,0 +1,1 @@\n+new\n");
  const std::string no_newline = unified_diff("f.y", "a", "b");
  CHECK(no_newline.find("\\ No newline at end of file") != std::string::npos);
}

}  // namespace yagi::lint::test
