// The syntax layer's structure queries: the enclosing ranges of an offset (selection ranges)
// and the call whose argument list an offset stands in (signature help).

#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "yagi/syntax/call_context.hpp"
#include "yagi/syntax/selection.hpp"

using yagi::ByteRange;
using yagi::syntax::call_at;
using yagi::syntax::CallContext;
using yagi::syntax::enclosing_ranges;
using yagi::syntax::SyntaxTree;

namespace {

/// The text with `|` removed, and where the `|` stood.
std::pair<std::string, uint32_t> cursor(const std::string& marked) {
  const size_t at = marked.find('|');
  REQUIRE(at != std::string::npos);
  return {marked.substr(0, at) + marked.substr(at + 1), static_cast<uint32_t>(at)};
}

std::vector<std::string> chain(const std::string& marked) {
  const auto [text, offset] = cursor(marked);
  const SyntaxTree tree = SyntaxTree::parse(text);
  std::vector<std::string> out;
  const std::vector<ByteRange> ranges = enclosing_ranges(tree, offset);
  for (size_t i = 0; i < ranges.size(); ++i) {
    // Each range strictly contains the one before it.
    if (i > 0) {
      CHECK(ranges[i].begin <= ranges[i - 1].begin);
      CHECK(ranges[i - 1].end <= ranges[i].end);
      CHECK(ranges[i] != ranges[i - 1]);
    }
    out.push_back(text.substr(ranges[i].begin, ranges[i].end - ranges[i].begin));
  }
  return out;
}

std::optional<CallContext> call(const std::string& marked) {
  const auto [text, offset] = cursor(marked);
  return call_at(SyntaxTree::parse(text), offset);
}

}  // namespace

TEST_CASE("selection: from the string literal out to the item and the file") {
  const std::string program = "fluent f[String];\nproc p()\n  goto(\"a\", \"b\");\nend proc\n";
  const std::vector<std::string> got =
      chain("fluent f[String];\nproc p()\n  goto(\"|a\", \"b\");\nend proc\n");
  REQUIRE(got.size() >= 5);
  CHECK(got[0] == "\"a\"");
  CHECK(got[1] == "(\"a\", \"b\")");
  CHECK(got[2] == "goto(\"a\", \"b\");");
  CHECK(got[got.size() - 2] == "proc p()\n  goto(\"a\", \"b\");\nend proc");
  CHECK(got.back() == program);
}

TEST_CASE("selection: a cursor right behind a name selects the name") {
  const std::vector<std::string> got = chain("proc p()\n  goto|(\"a\");\nend proc\n");
  REQUIRE(!got.empty());
  CHECK(got[0] == "goto");
  CHECK(got[1] == "goto(\"a\");");
}

TEST_CASE("selection: a variable inside a formula, through the formula's nodes") {
  const std::vector<std::string> got =
      chain("fluent f[String];\ntest not (<$|x> in f) and true;\n");
  REQUIRE(got.size() >= 6);
  CHECK(got[0] == "$x");
  CHECK(got[1] == "<$x>");
  CHECK(got[2] == "<$x> in f");
  CHECK(got[3] == "(<$x> in f)");
  CHECK(got[4] == "not (<$x> in f)");
  CHECK(got[5] == "not (<$x> in f) and true");
}

TEST_CASE("selection: whitespace, the end of the text, an empty text and broken input") {
  CHECK(chain("fluent f[String];\n|\n") == std::vector<std::string>{"fluent f[String];\n\n"});
  CHECK(chain("|") == std::vector<std::string>{""});
  CHECK(chain("f;|") == std::vector<std::string>{";", "f;"});
  CHECK(chain("f|;") == std::vector<std::string>{"f", "f;"});
  CHECK(chain("f |;") == std::vector<std::string>{";", "f ;"});
  // A syntax error: still a chain, ending with the whole text.
  const std::vector<std::string> broken = chain("proc p(\n  go|to(\"a\"\nend proc\n");
  CHECK(broken.front() == "goto");
  CHECK(broken.back() == "proc p(\n  goto(\"a\"\nend proc\n");
  // Offsets past the end are clamped.
  const SyntaxTree tree = SyntaxTree::parse("f;");
  CHECK(enclosing_ranges(tree, 99).back() == ByteRange{0, 2});
}

TEST_CASE("call_at: the active argument is the number of commas before the cursor") {
  std::optional<CallContext> c = call("proc p()\n  goto(|\"a\", \"b\");\nend proc\n");
  REQUIRE(c);
  CHECK(c->name == "goto");
  CHECK(c->name_range == ByteRange{11, 15});
  CHECK(c->open_paren == ByteRange{15, 16});
  CHECK(c->active_argument == 0);

  c = call("goto(\"a\", |\"b\");");
  REQUIRE(c);
  CHECK(c->active_argument == 1);
  c = call("goto(\"a\", \"b\"|);");
  REQUIRE(c);
  CHECK(c->active_argument == 1);
  // A comma inside a string is no separator.
  c = call("goto(\"a,b|\", \"c\");");
  REQUIRE(c);
  CHECK(c->active_argument == 0);
}

TEST_CASE("call_at: outside an argument list there is no call") {
  CHECK_FALSE(call("goto|(\"a\");"));
  CHECK_FALSE(call("goto(\"a\")|;"));
  CHECK_FALSE(call("goto(\"a\");|"));
  CHECK_FALSE(call("goto(\"a\"); |f;"));
  CHECK_FALSE(call("action goto(|$to) signal: \"go\"; end action"));
  CHECK_FALSE(call("proc p($a, |$b) f; end proc"));
  CHECK_FALSE(call("fluent f[String];\ntest (<\"a\"> in f|);"));
  CHECK_FALSE(call("if true then |f; end if"));
}

TEST_CASE("call_at: while the call is being typed, with the rest of the file after it") {
  std::optional<CallContext> c =
      call("proc p()\n  goto(\"a\", |\nend proc\n\nproc q()\n  f;\nend proc\n");
  REQUIRE(c);
  CHECK(c->name == "goto");
  CHECK(c->active_argument == 1);

  // A call right behind a declaration's `end action` is no declaration.
  c = call("action look() signal: \"l\"; end action\nlook(|");
  REQUIRE(c);
  CHECK(c->name == "look");

  c = call("if true then\n  goto(|\nend if\n");
  REQUIRE(c);
  CHECK(c->name == "goto");
  CHECK(c->active_argument == 0);

  c = call("while true do\n  goto(\"a\", \"b\", $x|\nend while\nf;\n");
  REQUIRE(c);
  CHECK(c->active_argument == 2);
}

TEST_CASE("call_at: commas of a nested tuple count for the tuple, not the call") {
  std::optional<CallContext> c = call("goto(\"x\", <\"a\", \"b\">, |");
  REQUIRE(c);
  CHECK(c->active_argument == 2);
  c = call("goto(\"x\", <\"a\", |");
  REQUIRE(c);
  CHECK(c->active_argument == 1);
  // The innermost call.
  // (Invalid YAGI, but typed: error recovery makes the inner name an ERROR token.)
  c = call("outer(\"x\", goto(\"a\", |");
  REQUIRE(c);
  CHECK(c->name == "goto");
  CHECK(c->active_argument == 1);
}

namespace {

std::vector<std::string> sample_texts() {
  std::vector<std::string> out;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(
           std::filesystem::path(YAGI_SOURCE_DIR) / "samples")) {
    if (!entry.is_regular_file() || entry.path().extension() != ".y") continue;
    std::ifstream in(entry.path(), std::ios::binary);
    std::ostringstream buffer;
    buffer << in.rdbuf();
    out.push_back(buffer.str());
  }
  REQUIRE(out.size() >= 3);
  return out;
}

/// The invariants of both queries at every offset of `text`.
void check_everywhere(const std::string& text, uint32_t step) {
  const SyntaxTree tree = SyntaxTree::parse(text);
  const auto size = static_cast<uint32_t>(text.size());
  for (uint32_t offset = 0; offset <= size; offset += step) {
    const std::vector<ByteRange> ranges = enclosing_ranges(tree, offset);
    REQUIRE(!ranges.empty());
    CHECK(ranges.back() == ByteRange{0, size});
    CHECK(ranges.front().begin <= offset);
    CHECK(offset <= ranges.front().end + 1);  // at most white space right behind a token
    for (size_t i = 1; i < ranges.size(); ++i) {
      CHECK(ranges[i].begin <= ranges[i - 1].begin);
      CHECK(ranges[i - 1].end <= ranges[i].end);
      CHECK(ranges[i] != ranges[i - 1]);
    }
    if (const std::optional<CallContext> c = call_at(tree, offset)) {
      CHECK(text.substr(c->name_range.begin, c->name_range.end - c->name_range.begin) == c->name);
      CHECK(text.substr(c->open_paren.begin, 1) == "(");
      CHECK(c->name_range.end <= c->open_paren.begin);
      CHECK(c->open_paren.end <= offset);
    }
  }
}

}  // namespace

TEST_CASE("selection and call_at: invariants at every offset of the samples, intact and broken") {
  for (const std::string& text : sample_texts()) {
    check_everywhere(text, 1);
    // Broken while typing: one character deleted here and there.
    for (size_t cut = 0; cut < text.size(); cut += 389) {
      check_everywhere(text.substr(0, cut) + text.substr(cut + 1), 7);
    }
  }
}
