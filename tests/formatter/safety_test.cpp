// The safety checks: outputs that change the program, lose or add a comment, or do not parse
// are refused; inputs with syntax errors are not formatted; no input crashes the formatter.

#include <doctest/doctest.h>

#include <random>

#include "test_support.hpp"
#include "verify.hpp"
#include "yagi/syntax/syntax_tree.hpp"

using namespace yagi;
using namespace yagi::format;

namespace {

/// What the safety check says about `after` as the formatting of `before`.
std::optional<Diagnostic> check(const std::string& before, const std::string& after,
                                bool tolerate = false) {
  const auto tree = syntax::SyntaxTree::parse(before);
  const CommentTable comments(tree);
  const Snapshot snapshot = take_snapshot(tree, comments, 0);
  return check_output(snapshot, before, after, tolerate, 0);
}

std::string refusal(const std::string& before, const std::string& after) {
  const auto problem = check(before, after);
  REQUIRE(problem.has_value());
  CHECK(problem->code == "F001");
  return problem->message;
}

}  // namespace

TEST_CASE("safety: whitespace changes and dropped empty statements are accepted") {
  CHECK_FALSE(check("f  ;  ;\nproc p() g; ; end proc", "f;\nproc p()\n  g;\nend proc\n"));
  CHECK_FALSE(check("// a  \nf; /* b */", "// a\nf; /* b */\n"));
  CHECK_FALSE(check("// doc  \nfluent f[String];", "// doc\nfluent f[String];\n"));
}

TEST_CASE("safety: an output that means another program is refused, with where") {
  CHECK(refusal("f += {\"a\"};", "f += {\"b\"};").find("at 1:7") != std::string::npos);
  CHECK(refusal("test (true);", "test true;").find("parentheses") != std::string::npos);
  CHECK(refusal("f += {\"a\"};", "f += {<\"a\">};").find("bare value") != std::string::npos);
  CHECK(refusal("f += <\"a\">;", "f += {<\"a\">};").find("tuple written as a set") !=
        std::string::npos);
  CHECK(refusal("f; g;", "f;").find("number of top-level items") != std::string::npos);
  CHECK(refusal("// doc\nfluent f[String];", "// doc\n\nfluent f[String];").find("doc comment") !=
        std::string::npos);
  CHECK(refusal("fluent f[{\"a1\", ..., \"a3\"}];", "fluent f[{\"a1\", \"a2\", \"a3\"}];")
            .find("domain value") != std::string::npos);
}

TEST_CASE("safety: a lost, added or changed comment is refused") {
  CHECK(refusal("f; // a\n", "f;\n").find("lost: // a") != std::string::npos);
  CHECK(refusal("f;\n", "f; /* b */\n").find("new: /* b */") != std::string::npos);
  CHECK(refusal("f; /* a  b */\n", "f; /* a b */\n").find("comments") != std::string::npos);
}

TEST_CASE("safety: an output with a syntax error is refused") {
  const std::string message = refusal("f;", "f");
  CAPTURE(message);
  CHECK(message.find("its output has a syntax error at 1:1 (unexpected end of file") !=
        std::string::npos);
  CHECK(refusal("if true then f; end if", "if true then f; end").find("syntax error") !=
        std::string::npos);
}

TEST_CASE("safety: with tolerate_errors, the output must keep the input's syntax errors") {
  CHECK_FALSE(check("f  ;\nproc p( g;", "f;\nproc p( g;\n", true));
  CHECK(check("f  ;\nproc p( g;", "f;\n", true).has_value());
}

TEST_CASE("syntax errors: reported, nothing formatted, the text unchanged") {
  const std::string text = "fluent f[String];\nwhile f == {} f; end while\n";
  const FormatResult result = format_text(text, {});
  CHECK(result.status == Status::kSyntaxErrors);
  CHECK(result.text == text);
  CHECK(result.edits.empty());
  REQUIRE_FALSE(result.diagnostics.empty());
  CHECK(result.diagnostics.all().front().code.starts_with("E00"));
}

TEST_CASE("tolerate_errors: broken items are copied, the others formatted") {
  FormatOptions options;
  options.tolerate_errors = true;
  const std::string text =
      "fluent   f[String];\n  while f == {} f; end while\nproc p() f; end proc\n";
  const FormatResult result = format_text(text, options);
  REQUIRE(result.status == Status::kFormatted);
  CHECK(result.text ==
        "fluent f[String];\n  while f == {} f; end while\nproc p()\n  f;\nend proc\n");
  CHECK_FALSE(result.diagnostics.empty());  // the syntax errors are still reported
}

TEST_CASE("deep nesting is refused, never a crash; long chains are fine") {
  std::string parens = "test ";
  for (int i = 0; i < 3000; ++i) parens += "(";
  parens += "true";
  for (int i = 0; i < 3000; ++i) parens += ")";
  parens += ";\n";
  CHECK(format_text(parens, {}).status == Status::kRefused);

  std::string ifs;
  for (int i = 0; i < 1500; ++i) ifs += "if true then\n";
  ifs += "f;\n";
  for (int i = 0; i < 1500; ++i) ifs += "end if\n";
  CHECK(format_text(ifs, {}).status == Status::kRefused);

  // Chains nest to the left; the printer walks them without recursion, and lowering (which
  // the safety check needs) accepts them up to its own limit of 1000 levels.
  std::string chain = "test true";
  for (int i = 0; i < 900; ++i) chain += " and true";
  chain += ";\n";
  CHECK(test::formatted(chain) == chain);
  std::string longer = "test true";
  for (int i = 0; i < 5000; ++i) longer += " and true";
  CHECK(format_text(longer + ";", {}).status == Status::kRefused);
  std::string concatenation = "$v = \"a\"";
  for (int i = 0; i < 5000; ++i) concatenation += " + $w";
  concatenation += ";\n";
  const FormatResult concatenated = format_text(concatenation, {});
  CHECK((concatenated.status == Status::kFormatted || concatenated.status == Status::kRefused));
}

TEST_CASE("robustness: random bytes and mutated programs never crash the formatter") {
  std::mt19937 random(20261212);
  const std::string alphabet =
      "fluent action proc if then else end while do ;:,(){}[]<>\"$_*+-=!"
      "/\n\t abcxyz// /* */ yagi-fmt: off on";
  const std::string sample = test::slurp(std::string(YAGI_SOURCE_DIR) + "/samples/blocks/blocks.y");
  FormatOptions tolerant;
  tolerant.tolerate_errors = true;
  for (int round = 0; round < 300; ++round) {
    std::string text;
    if (round % 2 == 0) {
      const size_t length = random() % 400;
      for (size_t i = 0; i < length; ++i) text += alphabet[random() % alphabet.size()];
    } else {
      text = sample;
      for (int edits = 0; edits < 4; ++edits) {
        const size_t at = random() % text.size();
        if (random() % 2 == 0) {
          text.erase(at, random() % 8);
        } else {
          text.insert(at, 1, alphabet[random() % alphabet.size()]);
        }
      }
    }
    CAPTURE(text);
    for (const FormatOptions& options : {FormatOptions{}, tolerant}) {
      const FormatResult once = format_text(text, options);
      if (once.status != Status::kFormatted) continue;
      const FormatResult twice = format_text(once.text, options);
      CHECK(twice.status == Status::kFormatted);
      CHECK(twice.text == once.text);
    }
  }
}
