// The style rules of docs/formatting.md, one at a time, on small inputs.

#include <doctest/doctest.h>

#include "test_support.hpp"

using namespace yagi::format;
using test::formatted;

namespace {

std::string with(const std::string& text, uint32_t width, uint32_t indent = 2) {
  FormatOptions options;
  options.line_width = width;
  options.indent = indent;
  return formatted(text, options);
}

}  // namespace

TEST_CASE("spaces: around binary operators, after commas, none inside brackets") {
  CHECK(formatted("test<\"a\",$x>in f  and   g=={ \"b\" ,<>}or(h!=f);") ==
        "test <\"a\", $x> in f and g == {\"b\", <>} or (h != f);\n");
  CHECK(formatted("f+=g-h+{<\"a\">};$v=\"a\"+$w;call( \"a\" , $v );") ==
        "f += g - h + {<\"a\">};\n$v = \"a\" + $w;\ncall(\"a\", $v);\n");
  CHECK(formatted("test not(true)and not not false;") == "test not (true) and not not false;\n");
  CHECK(formatted("fluent f [ String ] [ { \"a\" , ... , \"c\" } ] ;") ==
        "fluent f[String][{\"a\", ..., \"c\"}];\n");
  CHECK(formatted("action a ( $x , $y ) external ( $z ) end action") ==
        "action a($x, $y) external ($z)\nend action\n");
}

TEST_CASE("parentheses and the paper shorthand are kept as written") {
  const std::string text =
      "test ((<\"a\"> in f)) and (not (true));\n"
      "f += <\"a\">;\n"
      "f += {\"a\", $x};\n"
      "f += {<\"a\">};\n"
      "if (true) then\n  f;\nend if\n"
      "if true then\n  f;\nend if\n";
  CHECK(formatted(text) == text);
}

TEST_CASE("one statement per line, blocks indented, closers aligned with their opener") {
  CHECK(formatted("proc p() a(); b(); if true then c(); else d(); end   if end proc") ==
        "proc p()\n"
        "  a();\n"
        "  b();\n"
        "  if true then\n"
        "    c();\n"
        "  else\n"
        "    d();\n"
        "  end if\n"
        "end proc\n");
  CHECK(formatted("choose a(); or b(); or c(); end choose") ==
        "choose\n  a();\nor\n  b();\nor\n  c();\nend choose\n");
  CHECK(formatted("search while true do pick <$x> from f such foreach <$y> in g do a(); end for "
                  "end pick end while end search") ==
        "search\n"
        "  while true do\n"
        "    pick <$x> from f such\n"
        "      foreach <$y> in g do\n"
        "        a();\n"
        "      end for\n"
        "    end pick\n"
        "  end while\n"
        "end search\n");
  CHECK(formatted("exogenous-event e($a) f += <$a>; end exogenous-event") ==
        "exogenous-event e($a)\n  f += <$a>;\nend exogenous-event\n");
}

TEST_CASE("indentation and continuation lines follow the indent option") {
  CHECK(with("proc p() if true then a(); end if end proc", 100, 4) ==
        "proc p()\n    if true then\n        a();\n    end if\nend proc\n");
  // Continuation lines of a header are two levels in, apart from the body.
  CHECK(formatted("while true\nand false do a(); end while") ==
        "while true\n    and false do\n  a();\nend while\n");
  CHECK(formatted("test true\nand false;") == "test true\n  and false;\n");
}

TEST_CASE("section labels: at the action's indentation, content after them or indented") {
  CHECK(formatted("action a()\nprecondition : true ;\neffect :\nf += <\"a\">;\ng -= <\"b\">;\n"
                  "signal : \"s\" ;\nend action") ==
        "action a()\n"
        "precondition: true;\n"
        "effect:\n"
        "  f += <\"a\">;\n"
        "  g -= <\"b\">;\n"
        "signal: \"s\";\n"
        "end action\n");
  // One simple statement on the label's line stays there, if it fits.
  CHECK(formatted("action a()\neffect:   f += <\"a\">;\nend action") ==
        "action a()\neffect: f += <\"a\">;\nend action\n");
  CHECK(with("action a()\neffect: f += {<\"aaaa\">, <\"bbbb\">};\nend action", 25) ==
        "action a()\neffect:\n  f += {\n    <\"aaaa\">,\n    <\"bbbb\">\n  };\nend action\n");
  CHECK(formatted("action a()\neffect: if true then f; end if\nend action") ==
        "action a()\neffect:\n  if true then\n    f;\n  end if\nend action\n");
  CHECK(formatted("action a()\neffect: // why\n  f;\nend action") ==
        "action a()\neffect: // why\n  f;\nend action\n");
}

TEST_CASE("empty statements are removed, except the only statement of a block") {
  CHECK(formatted(";\nf;;\n;\n") == "f;\n");
  CHECK(formatted("proc p() ; f; ; end proc;") == "proc p()\n  f;\nend proc\n");
  CHECK(formatted("if true then ;; end if") == "if true then\n  ;\nend if\n");
  CHECK(formatted("f; ; // kept\ng;") == "f; // kept\ng;\n");
}

TEST_CASE("blank lines: at most one, where the author left some, never at block edges") {
  CHECK(formatted("\n\n\nf;\n\n\n\ng;\nh;\n\n\n") == "f;\n\ng;\nh;\n");
  CHECK(formatted("proc p()\n\n  f;\n\n  g;\n\nend proc\n") ==
        "proc p()\n  f;\n\n  g;\nend proc\n");
  CHECK(formatted("f;\n\n// c\n\n\ng;\n") == "f;\n\n// c\n\ng;\n");
  // A line holding only a dropped `;` is not a blank line.
  CHECK(formatted("f;\n;\ng;\n") == "f;\ng;\n");
}

TEST_CASE("the file: no leading blank lines, one final line break, empty stays empty") {
  CHECK(formatted("") == "");
  CHECK(formatted("   \n\n \t\n") == "");
  CHECK(formatted("f;") == "f;\n");
  CHECK(formatted("// only a comment") == "// only a comment\n");
  CHECK(formatted("/* a */\n\n\n/* b */") == "/* a */\n\n/* b */\n");
}

TEST_CASE("line breaks the author put at binary operators are kept, on their side") {
  CHECK(formatted("test true and\n      false or\n true;") ==
        "test true and\n  false or\n  true;\n");
  CHECK(formatted("test true\n      and false\n or true;") ==
        "test true\n  and false\n  or true;\n");
  CHECK(formatted("$v = \"a\"\n+ $b + \"c\";") == "$v = \"a\"\n  + $b + \"c\";\n");
  CHECK(formatted("f = g\n- h;") == "f = g\n  - h;\n");
  // Elsewhere, line breaks inside a statement are joined.
  CHECK(formatted("test\n<\"a\">\nin\nf;") == "test <\"a\"> in f;\n");
  CHECK(formatted("call(\n\"a\",\n\"b\"\n);") == "call(\"a\", \"b\");\n");
}

TEST_CASE("set literals break one element per line only when the line is too wide") {
  CHECK(with("f = {<\"a\">, <\"b\">};", 20) == "f = {<\"a\">, <\"b\">};\n");
  CHECK(with("f = {<\"a\">, <\"b\">, <\"c\">};", 20) ==
        "f = {\n  <\"a\">,\n  <\"b\">,\n  <\"c\">\n};\n");
  // A short literal far from where the line gets too wide stays whole.
  CHECK(with("test {\"a\"} == f and g == h and h == g and f == f;", 30) ==
        "test {\"a\"} == f and g == h and h == g and f == f;\n");
  // An empty set never breaks.
  CHECK(with("test fffffffffffffffffffffffffff == {};", 20) ==
        "test fffffffffffffffffffffffffff == {};\n");
  // In a header, the closing brace and the keyword follow on one line.
  CHECK(with("foreach <$a> in {<\"aaaa\">, <\"bbbb\">} do f; end for", 30) ==
        "foreach <$a> in {\n  <\"aaaa\">,\n  <\"bbbb\">\n} do\n  f;\nend for\n");
  // A comment inside a literal always breaks it.
  CHECK(formatted("f = {<\"a\">, // why\n<\"b\">};") ==
        "f = {\n  <\"a\">, // why\n  <\"b\">\n};\n");
}

TEST_CASE("domains fill the line, then move to continuation lines, then break") {
  CHECK(with("fluent f[{\"aa\", \"bb\"}][{\"cc\", \"dd\"}][String];", 30) ==
        "fluent f[{\"aa\", \"bb\"}]\n  [{\"cc\", \"dd\"}][String];\n");
  CHECK(with("fluent f[{\"aaaaaaaa\", \"bbbbbbbb\", \"cccccccc\"}];", 30) ==
        "fluent f[{\n  \"aaaaaaaa\",\n  \"bbbbbbbb\",\n  \"cccccccc\"\n}];\n");
  CHECK(with("fact f[String][{\"aaaaaaaa\", \"bbbbbbbb\", \"cccccccc\"}];", 30) ==
        "fact f[String]\n  [{\n    \"aaaaaaaa\",\n    \"bbbbbbbb\",\n    \"cccccccc\"\n  }];\n");
}

TEST_CASE("widths count characters, not bytes") {
  // 20 characters, 26 bytes: fits a width of 20.
  const std::string text = "f = {\"äöü\", \"éèê\"};\n";
  CHECK(with(text, 20) == text);
}

TEST_CASE("comments: end-of-line comments stay, own-line comments stay above") {
  CHECK(formatted("f; // a\n// b\ng; /* c */\n") == "f; // a\n// b\ng; /* c */\n");
  CHECK(formatted("f;    //    spaced   \t\n") == "f; //    spaced\n");
  CHECK(formatted("/* a */ f; /* b */ g;") == "/* a */ f; /* b */\ng;\n");
  CHECK(formatted("test /* a */ true /* b */ and /* c */ false /* d */;") ==
        "test /* a */ true /* b */ and /* c */ false /* d */;\n");
  CHECK(formatted("call(/* none */);") == "call(/* none */);\n");
  // A comment that ends a line keeps the line break after it.
  CHECK(formatted("$v = /* a */\n\"x\";") == "$v = /* a */\n  \"x\";\n");
  CHECK(formatted("$v = // a\n\"x\";") == "$v = // a\n  \"x\";\n");
}

TEST_CASE("comments: between `end` and its keyword, and between a label and its colon") {
  CHECK(formatted("if true then f; end /* a */ if") == "if true then\n  f;\nend if /* a */\n");
  CHECK(formatted("if true then f; end // a\n if\ng;") == "if true then\n  f;\nend if // a\ng;\n");
  CHECK(formatted("while true do f; end // a\n/* b */ while") ==
        "while true do\n  f;\nend while // a\n/* b */\n");
  CHECK(formatted("action a() precondition /* a */ : true; end action") ==
        "action a()\nprecondition: /* a */ true;\nend action\n");
}

TEST_CASE("comments: before a closer, the author's indentation decides the level") {
  CHECK(formatted("if true then\n  f;\n  // inner\nend if") ==
        "if true then\n  f;\n  // inner\nend if\n");
  CHECK(formatted("if true then\n  f;\n// outer\nend if") ==
        "if true then\n  f;\n// outer\nend if\n");
  CHECK(formatted("proc p()\n    f;\n        // deep\n    g();\n// outer\nend proc") ==
        "proc p()\n  f;\n  // deep\n  g();\n// outer\nend proc\n");
  CHECK(formatted("choose\n  f;\n      // inner\nor\n  g;\nend choose") ==
        "choose\n  f;\n  // inner\nor\n  g;\nend choose\n");
}

TEST_CASE("comments: block comments keep their inner lines") {
  const std::string text = "proc p()\n      /* one\n   two\n      three */\n  f;\nend proc\n";
  CHECK(formatted(text) == "proc p()\n  /* one\n   two\n      three */\n  f;\nend proc\n");
}

TEST_CASE("strings are printed as written, line breaks inside them included") {
  const std::string text = "$v = \"a\n   b  \";\n";
  CHECK(formatted(text) == text);
}

TEST_CASE("yagi-fmt: off ... on leaves a region untouched") {
  CHECK(formatted("f  ;\n// yagi-fmt: off\ng  ;  h ;\n// yagi-fmt: on\ni  ;\n") ==
        "f;\n// yagi-fmt: off\ng  ;  h ;\n// yagi-fmt: on\ni;\n");
  // Without `on`, to the end of the file.
  CHECK(formatted("f  ;\n//yagi-fmt:off\ng  ;\n\n\n") == "f;\n//yagi-fmt:off\ng  ;\n");
  // Inside a block; the formatter goes on with the indentation it had.
  CHECK(formatted("proc p()\nf;\n// yagi-fmt: off\n      g  ;\n// yagi-fmt: on\nh;\nend proc") ==
        "proc p()\n  f;\n  // yagi-fmt: off\n      g  ;\n// yagi-fmt: on\n  h;\nend proc\n");
  // Other comments mentioning yagi-fmt are ordinary comments.
  CHECK(formatted("// yagi-fmt: offline\nf  ;") == "// yagi-fmt: offline\nf;\n");
}

TEST_CASE("CRLF files stay CRLF") {
  CHECK(formatted("f ;\r\n// c  \r\nproc p() g; end proc\r\n") ==
        "f;\r\n// c\r\nproc p()\r\n  g;\r\nend proc\r\n");
}

TEST_CASE("edits: one edit covering the changed bytes") {
  const std::string text = "fluent f[String];\nproc p()\ng;\nend proc\n";
  const FormatResult result = format_text(text, {});
  REQUIRE(result.status == Status::kFormatted);
  REQUIRE(result.edits.size() == 1);
  const Edit& edit = result.edits.front();
  std::string applied = text;
  applied.replace(edit.range.begin, edit.range.end - edit.range.begin, edit.new_text);
  CHECK(applied == result.text);
  CHECK(edit.range.begin >= 27);  // the declaration and `proc p()\n` are left alone
  CHECK(format_text(result.text, {}).edits.empty());
}
