// Structural AST equality (yagi/ast/equal.hpp): what it ignores (ranges, ids, empty
// statements) and what it does not (everything else, including how a program was written).

#include <doctest/doctest.h>

#include <string>

#include "yagi/ast/equal.hpp"
#include "yagi/syntax/lower.hpp"
#include "yagi/syntax/syntax_tree.hpp"

using namespace yagi;

namespace {

ast::File lower_text(const std::string& text, FileId file = 0) {
  const auto tree = syntax::SyntaxTree::parse(text);
  syntax::NodeIdAllocator ids;
  DiagnosticList diagnostics;
  return syntax::lower(tree, file, ids, diagnostics);
}

bool same(const std::string& a, const std::string& b) {
  return ast::equal(lower_text(a), lower_text(b));
}

std::string difference(const std::string& a, const std::string& b) {
  const auto mismatch = ast::first_difference(lower_text(a), lower_text(b));
  REQUIRE(mismatch.has_value());
  return mismatch->what;
}

}  // namespace

TEST_CASE("ast equal: ranges, ids, files and layout do not matter") {
  const std::string program =
      "fluent f[{\"a\", \"b\"}];\n"
      "action a($x) external ($y)\nprecondition: <$x> in f;\neffect: f += <$y>;\n"
      "signal: \"s\" + $x;\nend action\n"
      "proc p($x)\n  if (<$x> in f) then a($x); else choose f; or test false; end choose "
      "end if\n  foreach <$z> in f do pick <$w> from f - {\"a\"} such search a($w); end search "
      "end pick end for\nend proc\n"
      "exogenous-event e() f = {}; end exogenous-event\n"
      "@include \"x.y\";\n$v = \"a\" + $v;\n";
  std::string spread;
  for (const char c : program) {
    spread += c;
    if (c == ';' || c == ',') spread += "\n\n   ";
  }
  CHECK(same(program, spread));
  // The same text as another file, with other ids, is equal.
  syntax::NodeIdAllocator many;
  for (int i = 0; i < 100; ++i) many.next();
  DiagnosticList diagnostics;
  const auto tree = syntax::SyntaxTree::parse(program);
  CHECK(ast::equal(lower_text(program), syntax::lower(tree, 7, many, diagnostics)));
}

TEST_CASE("ast equal: empty statements are ignored everywhere") {
  CHECK(same("f; g;", ";f;;g;;"));
  CHECK(same("proc p() f; end proc", "proc p() ; f; ; end proc;"));
  CHECK(same("if true then ; end if", "if true then ;; end if"));
  CHECK_FALSE(same("f;", "f; g;"));
}

TEST_CASE("ast equal: what the author wrote is compared") {
  CHECK(difference("test (true);", "test true;") == "formula parentheses");
  CHECK(difference("test ((true));", "test (true);") == "formula parentheses");
  CHECK(difference("f += {\"a\"};", "f += {<\"a\">};") == "bare value written for a 1-tuple");
  CHECK(difference("f += <\"a\">;", "f += {<\"a\">};") == "tuple written as a set");
  CHECK(difference("fluent f[{\"a1\", ..., \"a3\"}];", "fluent f[{\"a1\", \"a2\", \"a3\"}];") ==
        "domain value");
  CHECK(difference("// one\nfluent f[String];", "// two\nfluent f[String];") == "doc comment");
  CHECK(difference("action a() external ($x) end action", "action a() end action") ==
        "`external` list");
}

TEST_CASE("ast equal: every kind of difference is found") {
  CHECK(difference("f;", "g;") == "name `f` / `g`");
  CHECK(difference("f += g;", "f -= g;") == "assignment operator");
  CHECK(difference("test $a == $b;", "test $a != $b;") == "comparison operator");
  CHECK(difference("test true and false;", "test true or false;") == "formula kind");
  CHECK(difference("f = g + h;", "f = g - h;") == "set expression kind");
  CHECK(difference("a(\"x\");", "a(\"x\", \"y\");") == "number of arguments");
  CHECK(difference("$v = \"a\";", "$v = $a;") == "kind of tuple element or value");
  CHECK(difference("test <$x> in f;", "test <$y> in f;") == "text of a string or variable");
  CHECK(difference("if true then f; end if", "if true then f; else g; end if") == "`else` branch");
  CHECK(difference("choose f; or g; end choose", "choose f; or g; or h; end choose") ==
        "number of `choose` branches");
  CHECK(difference("fluent f[String];", "fact f[String];") == "fluent or fact");
  CHECK(difference("fluent f[String];", "fluent f[String][String];") == "arity");
  CHECK(difference("fluent f[String];", "fluent f[{\"a\"}];") == "`String` domain");
  CHECK(difference("@include \"a.y\";", "@include \"b.y\";") == "include path");
  CHECK(difference("proc p() f; end proc", "action p() end action") == "kind of top-level item");
  CHECK(difference("f; g;", "f;") == "number of top-level items");
  CHECK(difference("proc p($a) f; end proc", "proc p() f; end proc") == "number of parameters");
  CHECK(difference("action a() effect: f; end action", "action a() end action") ==
        "`effect:` section");
}

TEST_CASE("ast equal: the first difference is located in both files") {
  const std::string a = "f;\ng += {\"x\"};\n";
  const std::string b = "f;\n\n  g += {\"y\"};\n";
  const auto mismatch = ast::first_difference(lower_text(a), lower_text(b));
  REQUIRE(mismatch.has_value());
  CHECK(mismatch->left.bytes.begin == a.find("\"x\""));
  CHECK(mismatch->right.bytes.begin == b.find("\"y\""));
  // A missing item: the side that has no node there has an invalid range.
  const auto fewer = ast::first_difference(lower_text("f; g;"), lower_text("f;"));
  REQUIRE(fewer.has_value());
  CHECK(fewer->left.valid());
  CHECK_FALSE(fewer->right.valid());
}

TEST_CASE("ast equal: the node overloads") {
  const ast::File a = lower_text("if true then f; end if");
  const ast::File b = lower_text("if true then\n  f;\n  ;\nend if");
  const auto& sa = std::get<ast::Statement>(a.items[0].node);
  const auto& sb = std::get<ast::Statement>(b.items[0].node);
  CHECK(ast::equal(sa, sb));
  CHECK(ast::equal(sa.body, sb.body));
  CHECK(ast::equal(*sa.condition, *sb.condition));
  const ast::File c = lower_text("f = g + h;");
  const ast::File d = lower_text("f = g - h;");
  CHECK_FALSE(ast::equal(*std::get<ast::Statement>(c.items[0].node).set_value,
                         *std::get<ast::Statement>(d.items[0].node).set_value));
}

TEST_CASE("ast equal: doc comment lines lose trailing blanks, every line is kept") {
  const auto doc_after_trim = [](const std::string& text) {
    ast::File file = lower_text(text);
    ast::trim_doc_comment_lines(file);
    REQUIRE(file.items.size() == 1);
    return std::get<ast::RelationDecl>(file.items[0].node).doc;
  };
  CHECK(doc_after_trim("// a \t\n//  b\r\nfluent f;") == "a\n b");
  // An empty last line stays: "//   " and "//" are the same line once trimmed (found by the
  // `source` fuzz target, tests/fixtures/fuzz-regressions/source/).
  CHECK(doc_after_trim("// a\n//   \nfluent f;") == "a\n");
  CHECK(doc_after_trim("// a\n//\nfluent f;") == "a\n");
  CHECK(doc_after_trim("//\nfluent f;") == "");
  CHECK(doc_after_trim("fluent f;") == "");
}
