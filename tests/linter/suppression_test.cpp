// Inline suppression comments: scopes, codes and names, reasons, and what cannot be
// suppressed.

#include <doctest/doctest.h>

#include <algorithm>

#include "support.hpp"

namespace yagi::lint::test {

namespace {

size_t count(const LintedProgram& linted, const std::string& code) {
  const auto all = codes(linted.result);
  return static_cast<size_t>(std::count(all.begin(), all.end(), code));
}

}  // namespace

TEST_CASE("disable-next-line covers the next line only") {
  const auto linted = lint_text(
      "// yagi-lint: disable-next-line L301 -- kept for later\n"
      "fluent a;\n"
      "fluent b;\n");
  CHECK(count(linted, "L301") == 1);  // b
  CHECK(count(linted, "L901") == 0);
}

TEST_CASE("disable ... enable covers a range, by code or by name") {
  const auto linted = lint_text(
      "// yagi-lint: disable unused-relation\n"
      "fluent a;\n"
      "fluent b;\n"
      "// yagi-lint: enable unused-relation\n"
      "fluent c;\n");
  CHECK(count(linted, "L301") == 1);  // c
  CHECK(count(linted, "L901") == 0);
}

TEST_CASE("an enable closes only what it names; a bare enable closes everything") {
  const auto linted = lint_text(
      "/* yagi-lint: disable L301, L302 */\n"
      "fluent a;\n"
      "// yagi-lint: enable L301\n"
      "fluent b;\n"
      "action x()\nsignal: \"x\";\nend action\n"
      "// yagi-lint: enable\n"
      "action y()\nsignal: \"y\";\nend action\n");
  CHECK(count(linted, "L301") == 1);  // b
  CHECK(count(linted, "L302") == 1);  // y
}

TEST_CASE("disable-file covers the whole file; without codes, every lint rule") {
  const auto linted = lint_text(
      "fluent a;\n"
      "action x()\nsignal: \"x\";\nend action\n"
      "// yagi-lint: disable-file -- generated code\n"
      ";\n");
  CHECK(linted.result.findings.empty());
}

TEST_CASE("core errors cannot be suppressed; the core warning W001 can") {
  const auto linted = lint_text(
      "fluent f[{\"a\"}];\n"
      "f = {\"a\"};\n"
      "// yagi-lint: disable-next-line W001 -- deliberate\n"
      "test <\"b\"> in f;\n"
      "// yagi-lint: disable-next-line E020\n"
      "undeclared;\n");
  CHECK(count(linted, "W001") == 0);
  CHECK(count(linted, "E020") == 1);
  CHECK(count(linted, "L902") == 1);
}

TEST_CASE("an unused suppression is reported, with a safe fix that removes it") {
  const auto linted = lint_text(
      "fluent a;\n"
      "a = {<>};\n"
      "a;  // yagi-lint: disable-line L301\n");
  REQUIRE(count(linted, "L901") == 1);
  const Finding& f = linted.result.findings.front();
  CHECK(f.applicability == Applicability::kSafe);
  CHECK(f.diagnostic.message.find("L301 (unused-relation)") != std::string::npos);
}

TEST_CASE("a marker inside a string is not a directive") {
  const auto linted = lint_text(
      "fluent log_entries[String];\n"
      "log_entries = {\"// yagi-lint: disable-file\"};\n"
      "fluent a;\n"
      "log_entries;\n");
  CHECK(count(linted, "L301") == 1);
  CHECK(count(linted, "L902") == 0);
}

TEST_CASE("a comment that only mentions yagi-lint is not a directive") {
  const auto linted = lint_text("// run yagi-lint: it finds things\nfluent a;\n");
  CHECK(count(linted, "L902") == 0);
  CHECK(count(linted, "L301") == 1);
}

TEST_CASE("config can turn the suppression rules off") {
  LintConfig config;
  config.ignore = {"L9"};
  const auto linted =
      lint_text("fluent a;\na = {<>};\na;  // yagi-lint: disable-line L301 L777\n", config);
  CHECK(linted.result.findings.empty());
}

}  // namespace yagi::lint::test
