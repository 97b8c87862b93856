#include <doctest/doctest.h>

#include <random>
#include <string>

#include "diagnostics.hpp"
#include "document.hpp"

using yagi::Encoding;
using yagi::LineIndex;
using yagi::Position;
using yagi::SourceFile;
using yagi::lsp::Document;
using yagi::lsp::TextRange;
using yagi::syntax::SyntaxTree;

namespace {

bool continuation(char c) { return (static_cast<unsigned char>(c) & 0xC0) == 0x80; }

/// A random byte offset at a character boundary.
uint32_t boundary(const std::string& text, std::mt19937& rng) {
  uint32_t offset =
      std::uniform_int_distribution<uint32_t>(0, static_cast<uint32_t>(text.size()))(rng);
  while (offset < text.size() && continuation(text[offset])) ++offset;
  return offset;
}

Position utf16_position(const std::string& text, uint32_t offset) {
  return LineIndex(text).position(text, offset, Encoding::kUtf16);
}

}  // namespace

TEST_CASE("document: an incremental change at UTF-16 positions edits text and tree") {
  Document doc("file:///t.y", "/t.y", 1, "fluent f[{\"ä\", \"漢字\"}];\nf = {<\"😀\">};\n");
  // Line 1, after `f = {<"😀` : 😀 is two UTF-16 units.
  doc.apply_change(TextRange{{1, 7}, {1, 9}}, "ä", Encoding::kUtf16);
  CHECK(doc.text() == "fluent f[{\"ä\", \"漢字\"}];\nf = {<\"ä\">};\n");
  doc.apply_change(TextRange{{0, 16}, {0, 18}}, "x", Encoding::kUtf16);
  CHECK(doc.text() == "fluent f[{\"ä\", \"x\"}];\nf = {<\"ä\">};\n");
  CHECK(yagi::syntax::sexp(doc.tree().root()) ==
        yagi::syntax::sexp(SyntaxTree::parse(doc.text()).root()));
  doc.apply_change(std::nullopt, "fluent g[String];\n", Encoding::kUtf16);
  CHECK(doc.text() == "fluent g[String];\n");
}

TEST_CASE("document: thousands of random edits keep the incremental tree equal to a full parse") {
  const char* fragments[] = {"ä",
                             "漢字",
                             "😀",
                             "\n",
                             " ",
                             "fluent f[String];",
                             "\"",
                             "/*",
                             "*/",
                             "<\"x\">",
                             "if ",
                             "end if",
                             "{",
                             "}",
                             ";",
                             "// comment 😀\n",
                             "action a($x)\nend action\n",
                             "f += <$x>;",
                             "while true do\n",
                             "end while\n",
                             "$",
                             "(",
                             ")",
                             ",",
                             "..."};
  const std::string start =
      "// Everyone greeted so far, ä.\n"
      "fluent greeted[{\"ä\", \"漢字\", \"😀\"}];\n\n"
      "action greet($who)\n"
      "precondition: not (<$who> in greeted);\n"
      "effect: greeted += <$who>;\n"
      "signal: \"say 😀 \" + $who;\n"
      "end action\n\n"
      "greet(\"漢字\");\n";
  Document doc("file:///r.y", "/r.y", 1, start);
  std::string expected = start;
  std::mt19937 rng(20261212);
  size_t reused = 0;  // top-level items whose syntax findings were carried over
  for (int step = 0; step < 3000; ++step) {
    const uint32_t begin = boundary(expected, rng);
    uint32_t end = begin;
    const bool remove = expected.size() > 3000 || rng() % 3 == 0;
    if (remove) {
      end = std::min<uint32_t>(static_cast<uint32_t>(expected.size()),
                               begin + static_cast<uint32_t>(rng() % 24));
      while (end < expected.size() && continuation(expected[end])) ++end;
    }
    const std::string inserted = rng() % 4 == 0 ? "" : fragments[rng() % std::size(fragments)];
    const TextRange range{utf16_position(expected, begin), utf16_position(expected, end)};
    doc.apply_change(range, inserted, Encoding::kUtf16);
    expected = expected.substr(0, begin) + inserted + expected.substr(end);
    REQUIRE(doc.text() == expected);
    const std::string incremental = yagi::syntax::sexp(doc.tree().root());
    const std::string full = yagi::syntax::sexp(SyntaxTree::parse(expected).root());
    if (incremental != full) {
      FAIL_CHECK("step " << step << ": trees differ for\n" << expected);
      break;
    }
    // The syntax diagnostics that reuse unchanged items' findings equal a fresh walk.
    const SourceFile source{0, doc.path(), doc.text(), doc.lines()};
    yagi::DiagnosticList fresh;
    yagi::syntax::syntax_diagnostics(doc.tree(), source, fresh);
    const std::vector<yagi::lsp::LspDiagnostic> cached =
        yagi::lsp::syntax_diagnostics(doc, yagi::lsp::DocsLinks{}, Encoding::kUtf8);
    reused += doc.syntax_cache().reused;
    REQUIRE(cached.size() == fresh.size());
    for (size_t i = 0; i < cached.size(); ++i) {
      const yagi::Diagnostic& d = fresh.all()[i];
      CHECK(cached[i].bytes == d.range.bytes);
      CHECK(cached[i].item["code"] == d.code);
      CHECK(cached[i].item["message"] == d.message);
    }
  }
  CHECK(reused > 0);
}

TEST_CASE("document: positions past a line's end or the last line are clamped") {
  Document doc("file:///c.y", "/c.y", 1, "ab\ncd");
  doc.apply_change(TextRange{{0, 99}, {1, 0}}, "", Encoding::kUtf16);
  CHECK(doc.text() == "abcd");
  doc.apply_change(TextRange{{7, 0}, {7, 0}}, "!", Encoding::kUtf16);
  CHECK(doc.text() == "abcd!");
  CHECK(yagi::syntax::sexp(doc.tree().root()) ==
        yagi::syntax::sexp(SyntaxTree::parse(doc.text()).root()));
}
