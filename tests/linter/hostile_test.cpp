// Programs shaped to make a rule's work explode: each must lint in memory and time
// proportional to its size (a rule that took exponential time would make the language
// server, which lints on every change, hang), and still report what it should.

#include <doctest/doctest.h>

#include <algorithm>

#include "support.hpp"

namespace yagi::lint::test {

TEST_CASE("L101 follows a ladder of diamonds without enumerating every chain") {
  // p0 calls p1 twice, p1 calls p2 twice, ...: 2^40 chains lead from p0 to the action.
  constexpr int kDepth = 40;
  std::string text = "fluent at[{\"a\", \"b\"}];\n";
  for (int i = 0; i < kDepth; ++i) {
    const std::string next = "p" + std::to_string(i + 1);
    text +=
        "proc p" + std::to_string(i) + "($x)\n  " + next + "($x);\n  " + next + "($x);\nend proc\n";
  }
  text += "action p" + std::to_string(kDepth) + "($x)\neffect: at += <$x>;\nend action\n";
  text += "p0(\"c\");\n";
  const LintedProgram linted = lint_text(text);
  const std::vector<std::string> found = codes(linted.result);
  REQUIRE(std::count(found.begin(), found.end(), "L101") == 1);
  for (const Finding& f : linted.result.findings) {
    if (f.rule != "argument-outside-domain") continue;
    // The first chain: through the first call of each procedure.
    CHECK(f.diagnostic.message.find("passed on to p1() at 3:3 → passed on to p2() at 7:3") !=
          std::string::npos);
    CHECK(f.diagnostic.message.find("column 1 of `at`") != std::string::npos);
  }
}

}  // namespace yagi::lint::test
