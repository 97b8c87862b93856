// Data-driven: every fixture under tests/fixtures/lint produces exactly the findings its
// comments expect, every rule is expected by a fixture named after it, and every sample
// lints clean.

#include <doctest/doctest.h>

#include <algorithm>

#include "support.hpp"
#include "yagi/lint/registry.hpp"

namespace yagi::lint::test {

namespace {

std::vector<fs::path> programs_in(const fs::path& dir, bool recursive) {
  std::vector<fs::path> files;
  auto add = [&](const fs::directory_entry& e) {
    if (e.is_regular_file() && e.path().extension() == ".y") files.push_back(e.path());
  };
  if (recursive) {
    for (const auto& e : fs::recursive_directory_iterator(dir)) add(e);
  } else {
    for (const auto& e : fs::directory_iterator(dir)) add(e);
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

TEST_CASE("every lint fixture produces exactly its expected findings") {
  const auto fixtures = programs_in(kSource / "tests" / "fixtures" / "lint", false);
  REQUIRE(fixtures.size() >= all_rules().size());
  std::set<std::string> covered;
  for (const fs::path& fixture : fixtures) {
    CAPTURE(fixture.filename().string());
    const LintedProgram linted = lint_path(fixture);
    REQUIRE(linted.program.loaded);
    const auto expected = expectations(linted.program);
    for (const auto& e : expected) covered.insert(std::get<2>(e));
    const auto actual = findings(linted);
    INFO("expected:\n"
         << describe(expected) << "actual:\n"
         << describe(actual) << "messages:\n"
         << messages(linted));
    CHECK(actual == expected);
  }
  for (const Rule* rule : all_rules()) {
    const std::string code(rule->info().code);
    CAPTURE(code);
    CHECK_MESSAGE(covered.count(code) == 1, "no fixture expects this rule");
    const fs::path own = kSource / "tests" / "fixtures" / "lint" /
                         (code + "-" + std::string(rule->info().name) + ".y");
    CHECK_MESSAGE(fs::exists(own), "missing fixture " << own.filename().string());
  }
}

TEST_CASE("every sample lints clean, at every level") {
  const auto samples = programs_in(kSource / "samples", true);
  REQUIRE(samples.size() >= 6);
  for (const fs::path& sample : samples) {
    CAPTURE(sample.string());
    const LintedProgram linted = lint_path(sample);
    REQUIRE(linted.program.loaded);
    INFO("findings:\n" << messages(linted));
    CHECK(linted.result.findings.empty());
  }
}

TEST_CASE("core diagnostics are all reported, and core errors cannot be turned off") {
  LintConfig config;
  config.select = std::vector<std::string>{"L3"};
  config.ignore = {"ALL"};
  const LintedProgram linted =
      lint_text("fluent f[{\"a\"}];\nf = {\"a\"};\nundeclared;\ntest <\"x\"> in f;\n", config);
  const auto found = codes(linted.result);
  CHECK(std::count(found.begin(), found.end(), "E020") == 1);
  CHECK(linted.result.has_errors());
  // W001 is a warning of the core, configurable like a rule: `ignore = ["ALL"]` turned it off.
  CHECK(std::count(found.begin(), found.end(), "W001") == 0);
  CHECK(found.size() == 1);
}

TEST_CASE("the registry: unique codes and names, kebab-case, grouped by category") {
  std::set<std::string> seen;
  for (const Rule* rule : all_rules()) {
    const RuleInfo& info = rule->info();
    CAPTURE(std::string(info.code));
    CHECK(seen.insert(std::string(info.code)).second);
    CHECK(seen.insert(std::string(info.name)).second);
    REQUIRE(info.code.size() == 4);
    CHECK(info.code[0] == 'L');
    const int group = info.code[1] - '0';
    const int expected_group =
        info.category == Category::kSuppressions ? 9 : static_cast<int>(info.category) + 1;
    CHECK(group == expected_group);
    CHECK(std::all_of(info.name.begin(), info.name.end(),
                      [](char c) { return (c >= 'a' && c <= 'z') || c == '-'; }));
    CHECK_FALSE(info.summary.empty());
    CHECK(find_rule(info.code) == rule);
    CHECK(find_rule(info.name) == rule);
  }
}

}  // namespace yagi::lint::test
