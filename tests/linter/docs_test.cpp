// Every rule has a documentation page with the required sections, whose bad example really
// produces the rule's finding and whose good example really does not; docs/linting.md's
// table lists every rule with its real default.

#include <doctest/doctest.h>

#include <algorithm>
#include <regex>

#include "support.hpp"
#include "yagi/lint/registry.hpp"

namespace yagi::lint::test {

namespace {

/// The first ```yagi block after `heading`.
std::string example(const std::string& page, const std::string& heading) {
  const size_t at = page.find("\n" + heading + "\n");
  if (at == std::string::npos) return "";
  const size_t open = page.find("```yagi\n", at);
  if (open == std::string::npos) return "";
  const size_t begin = open + 8;
  const size_t close = page.find("\n```", begin);
  return close == std::string::npos ? "" : page.substr(begin, close - begin + 1);
}

}  // namespace

TEST_CASE("every rule has a page whose examples are verified") {
  for (const Rule* rule : all_rules()) {
    const RuleInfo& info = rule->info();
    const std::string code(info.code);
    CAPTURE(code);
    const fs::path page_path = kSource / "docs" / "rules" / (code + ".md");
    REQUIRE(fs::exists(page_path));
    const std::string page = read_file(page_path);
    CHECK(page.rfind("# " + code + " " + std::string(info.name) + "\n", 0) == 0);
    for (const char* section :
         {"## What it finds", "## Why it matters", "## Bad", "## Good", "## Fix"}) {
      CHECK_MESSAGE(page.find(std::string("\n") + section + "\n") != std::string::npos,
                    "missing section " << section);
    }
    CHECK(page.find("| Default | " + std::string(level_name(info.default_level)) + " |") !=
          std::string::npos);
    const std::string bad = example(page, "## Bad");
    const std::string good = example(page, "## Good");
    REQUIRE_FALSE(bad.empty());
    REQUIRE_FALSE(good.empty());
    const auto bad_codes = codes(lint_text(bad).result);
    const auto good_linted = lint_text(good);
    INFO("bad example findings: " << bad_codes.size() << "\ngood example findings:\n"
                                  << messages(good_linted));
    CHECK(std::count(bad_codes.begin(), bad_codes.end(), code) >= 1);
    CHECK(good_linted.result.findings.empty());
  }
}

TEST_CASE("docs/linting.md lists every rule with its default level") {
  const std::string overview = read_file(kSource / "docs" / "linting.md");
  for (const Rule* rule : all_rules()) {
    const RuleInfo& info = rule->info();
    const std::string row = "| [" + std::string(info.code) + "](rules/" + std::string(info.code) +
                            ".md) | " + std::string(info.name) + " | " +
                            level_name(info.default_level) + " |";
    CHECK_MESSAGE(overview.find(row) != std::string::npos, "missing row: " << row);
  }
}

}  // namespace yagi::lint::test
