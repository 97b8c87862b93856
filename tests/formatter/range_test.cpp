// Range formatting (format_range): only the statements the lines touch change, widened to
// whole statements and to lines that hold nothing else.

#include <doctest/doctest.h>

#include "test_support.hpp"
#include "yagi/syntax/syntax_tree.hpp"

using namespace yagi;
using namespace yagi::format;

namespace {

std::string in_range(const std::string& text, uint32_t first, uint32_t last,
                     const FormatOptions& options = {}) {
  const auto tree = syntax::SyntaxTree::parse(text);
  const FormatResult result = format_range(tree, {first, last}, options);
  REQUIRE(result.status == Status::kFormatted);
  // The edits reproduce the text.
  std::string applied = text;
  for (auto it = result.edits.rbegin(); it != result.edits.rend(); ++it) {
    applied.replace(it->range.begin, it->range.end - it->range.begin, it->new_text);
  }
  CHECK(applied == result.text);
  return result.text;
}

const std::string kProgram =
    "fluent   f[String];\n"              // 1
    "proc p()\n"                         // 2
    "    a(  );\n"                       // 3
    "    if true then   b( ); end if\n"  // 4
    "    c(  );  d(  );\n"               // 5
    "    while  true do\n"               // 6
    "          e(  );\n"                 // 7
    "    end while\n"                    // 8
    "end proc\n"                         // 9
    "g  ;\n";                            // 10

}  // namespace

TEST_CASE("range: one statement inside a block") {
  CHECK(in_range(kProgram, 3, 3) ==
        "fluent   f[String];\n"
        "proc p()\n"
        "  a();\n"
        "    if true then   b( ); end if\n"
        "    c(  );  d(  );\n"
        "    while  true do\n"
        "          e(  );\n"
        "    end while\n"
        "end proc\n"
        "g  ;\n");
}

TEST_CASE("range: a statement in a nested block keeps its place in the output") {
  CHECK(in_range(kProgram, 7, 7) ==
        "fluent   f[String];\n"
        "proc p()\n"
        "    a(  );\n"
        "    if true then   b( ); end if\n"
        "    c(  );  d(  );\n"
        "    while  true do\n"
        "    e();\n"
        "    end while\n"
        "end proc\n"
        "g  ;\n");
}

TEST_CASE("range: widened to statements sharing a line, and to the enclosing statement") {
  const std::string out = in_range(kProgram, 5, 5);
  CHECK(out.find("  c();\n  d();\n") != std::string::npos);
  CHECK(out.find("    a(  );\n") != std::string::npos);
  // The while's header line: the whole while statement.
  const std::string loop = in_range(kProgram, 6, 6);
  CHECK(loop.find("  while true do\n    e();\n  end while\n") != std::string::npos);
  CHECK(loop.find("    c(  );  d(  );\n") != std::string::npos);
  // A block statement on the line of `then`: the if statement.
  const std::string branch = in_range(kProgram, 4, 4);
  CHECK(branch.find("  if true then\n    b();\n  end if\n") != std::string::npos);
}

TEST_CASE("range: top-level items, several lines, and the whole file") {
  CHECK(in_range(kProgram, 10, 10).ends_with("end proc\ng;\n"));
  CHECK(in_range(kProgram, 1, 1).starts_with("fluent f[String];\nproc p()\n    a(  );\n"));
  CHECK(in_range(kProgram, 1, 10) == test::formatted(kProgram));
  const std::string all = test::formatted(kProgram);
  const size_t proc = all.find("proc p()");
  const size_t end = all.find("end proc\n") + 9;
  CHECK(in_range(kProgram, 2, 9) ==
        "fluent   f[String];\n" + all.substr(proc, end - proc) + "g  ;\n");
}

TEST_CASE("range: blank lines, comment lines and lines past the end") {
  const std::string text = "f  ;\n\n\ng  ;\n";
  CHECK(in_range(text, 2, 3) == text);    // nothing but blank lines
  CHECK(in_range(text, 40, 50) == text);  // past the end
  CHECK(in_range("f  ;\n// c\ng  ;\n", 2, 2) == "f  ;\n// c\ng  ;\n");
  // Comments inside the range go with the statement below them.
  CHECK(in_range("proc p()\n  f;\n      // c\n      g  ;\nend proc\n", 3, 4) ==
        "proc p()\n  f;\n  // c\n  g;\nend proc\n");
}

TEST_CASE("range: a file with syntax errors is not formatted") {
  const auto tree = syntax::SyntaxTree::parse("f  ;\nproc p( g; end proc\n");
  const FormatResult result = format_range(tree, {1, 1}, {});
  CHECK(result.status == Status::kSyntaxErrors);
  CHECK(result.text == "f  ;\nproc p( g; end proc\n");
  CHECK(result.edits.empty());
}

TEST_CASE("items: the top-level items a byte range touches, whole") {
  const std::string all = test::formatted(kProgram);
  const size_t proc = all.find("proc p()");
  const size_t end = all.find("end proc\n") + 9;
  const std::string proc_formatted =
      "fluent   f[String];\n" + all.substr(proc, end - proc) + "g  ;\n";
  auto items = [](const std::string& text, uint32_t begin, uint32_t end_byte) {
    const auto tree = syntax::SyntaxTree::parse(text);
    return format_items(tree, ByteRange{begin, end_byte}, {});
  };
  // A range on one statement inside the procedure formats all of the procedure.
  const uint32_t inner = static_cast<uint32_t>(kProgram.find("e(  )"));
  CHECK(items(kProgram, inner, inner + 2).text == proc_formatted);
  // A cursor (empty range) inside, or right behind, an item stands for it.
  CHECK(items(kProgram, inner, inner).text == proc_formatted);
  const uint32_t g_end = static_cast<uint32_t>(kProgram.size() - 1);
  CHECK(items(kProgram, g_end, g_end).text.ends_with("end proc\ng;\n"));
  // Two items.
  CHECK(items(kProgram, 0, inner).text.starts_with("fluent f[String];\nproc p()\n  a();\n"));
  // No item touched: nothing changes; syntax errors: refused as everywhere.
  const std::string blank = "f  ;\n\n\ng  ;\n";
  const FormatResult none = items(blank, 6, 6);
  CHECK(none.ok());
  CHECK_FALSE(none.changed());
  CHECK(items("f  ;\nproc p( g; end proc\n", 0, 2).status == Status::kSyntaxErrors);
}
