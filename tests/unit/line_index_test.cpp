// LineIndex: byte offsets <-> (line, column) in UTF-8, UTF-16 and code-point columns.

#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "yagi/source/line_index.hpp"
#include "yagi/source/source.hpp"

using yagi::Encoding;
using yagi::LineIndex;
using yagi::Position;

namespace {

constexpr Encoding kAllEncodings[] = {Encoding::kUtf8, Encoding::kUtf16, Encoding::kUtf32};

Position at(const std::string& text, uint32_t offset, Encoding encoding) {
  return LineIndex(text).position(text, offset, encoding);
}

uint32_t offset_of(const std::string& text, Position position, Encoding encoding) {
  return LineIndex(text).offset(text, position, encoding);
}

// One character of a test text with its width in each encoding (bytes, UTF-16 units, code
// points), so expected columns are spelled out instead of recomputed by the code under test.
struct Piece {
  std::string bytes;
  uint32_t utf16;
  uint32_t utf32;
};

uint32_t width(const Piece& piece, Encoding encoding) {
  switch (encoding) {
    case Encoding::kUtf8:
      return static_cast<uint32_t>(piece.bytes.size());
    case Encoding::kUtf16:
      return piece.utf16;
    case Encoding::kUtf32:
      return piece.utf32;
  }
  return 0;
}

// A YAGI-looking text mixing ASCII, 2-, 3- and 4-byte characters (in a string and in a
// comment), CRLF and LF line ends, invalid bytes, and no final newline.
std::vector<Piece> mixed_pieces() {
  std::vector<Piece> p;
  auto ascii = [&p](const std::string& s) {
    for (char c : s) p.push_back({std::string(1, c), 1, 1});
  };
  ascii("f += {\"");
  p.push_back({"ä", 1, 1});
  p.push_back({"漢", 1, 1});
  p.push_back({"字", 1, 1});
  p.push_back({"😀", 2, 1});
  ascii("\"};");
  p.push_back({"\r\n", 0, 0});  // a line break: no column of its own
  ascii("// ");
  p.push_back({"😀", 2, 1});
  p.push_back({"ä", 1, 1});
  p.push_back({"\n", 0, 0});
  p.push_back({"\xFF", 1, 1});  // never valid in UTF-8
  p.push_back({"\xE6", 1, 1});  // a 3-byte lead byte cut short by ...
  p.push_back({"\xBC", 1, 1});  // ... its only continuation and then ASCII
  ascii("x");
  p.push_back({"\xC0", 1, 1});  // an overlong form of '/': two invalid bytes
  p.push_back({"\xAF", 1, 1});
  p.push_back({"\xED", 1, 1});  // an encoded surrogate: three invalid bytes
  p.push_back({"\xA0", 1, 1});
  p.push_back({"\x80", 1, 1});
  p.push_back({"字", 1, 1});
  return p;
}

std::string join(const std::vector<Piece>& pieces) {
  std::string text;
  for (const Piece& piece : pieces) text += piece.bytes;
  return text;
}

}  // namespace

TEST_CASE("an empty text has one empty line and clamps everything to offset 0") {
  const std::string text;
  const LineIndex index(text);
  CHECK(index.line_count() == 1);
  CHECK(index.line_start(0) == 0);
  for (Encoding e : kAllEncodings) {
    CHECK(index.position(text, 0, e) == Position{0, 0});
    CHECK(index.position(text, 7, e) == Position{0, 0});
    CHECK(index.offset(text, {0, 0}, e) == 0);
    CHECK(index.offset(text, {0, 5}, e) == 0);
    CHECK(index.offset(text, {3, 1}, e) == 0);
  }
}

TEST_CASE("a default-constructed index is the index of the empty text") {
  const LineIndex index;
  CHECK(index.line_count() == 1);
  CHECK(index.position("", 0, Encoding::kUtf16) == Position{0, 0});
}

TEST_CASE("lines end at LF; text without a final newline") {
  const std::string text = "ab\ncd";
  const LineIndex index(text);
  REQUIRE(index.line_count() == 2);
  CHECK(index.line_start(1) == 3);
  CHECK(index.position(text, 2, Encoding::kUtf8) == Position{0, 2});  // at the LF: line end
  CHECK(index.position(text, 3, Encoding::kUtf8) == Position{1, 0});
  CHECK(index.position(text, 5, Encoding::kUtf8) == Position{1, 2});   // end of text
  CHECK(index.position(text, 99, Encoding::kUtf8) == Position{1, 2});  // clamped
  CHECK(index.offset(text, {0, 99}, Encoding::kUtf8) == 2);  // past the line: before the LF
  CHECK(index.offset(text, {1, 99}, Encoding::kUtf16) == 5);
  CHECK(index.offset(text, {2, 0}, Encoding::kUtf8) == 5);  // past the last line: text end
}

TEST_CASE("a final newline starts an empty last line") {
  const std::string text = "ab\n";
  const LineIndex index(text);
  REQUIRE(index.line_count() == 2);
  CHECK(index.position(text, 3, Encoding::kUtf16) == Position{1, 0});
  CHECK(index.offset(text, {1, 0}, Encoding::kUtf16) == 3);
  CHECK(index.offset(text, {1, 4}, Encoding::kUtf16) == 3);
}

TEST_CASE("CRLF: the CR belongs to the line break") {
  const std::string text = "ab\r\ncd\r\n";
  const LineIndex index(text);
  REQUIRE(index.line_count() == 3);
  CHECK(index.line_start(1) == 4);
  CHECK(index.line_start(2) == 8);
  for (Encoding e : kAllEncodings) {
    CHECK(index.position(text, 2, e) == Position{0, 2});  // at the CR
    CHECK(index.position(text, 3, e) == Position{0, 2});  // between CR and LF: line end
    CHECK(index.position(text, 4, e) == Position{1, 0});
    CHECK(index.position(text, 8, e) == Position{2, 0});
    CHECK(index.offset(text, {0, 2}, e) == 2);
    CHECK(index.offset(text, {0, 3}, e) == 2);  // never inside the line break
    CHECK(index.offset(text, {1, 99}, e) == 6);
  }
}

TEST_CASE("a lone CR is not a line break") {
  const std::string text = "a\rb\n\rc";
  const LineIndex index(text);
  REQUIRE(index.line_count() == 2);
  CHECK(index.position(text, 2, Encoding::kUtf8) == Position{0, 2});
  CHECK(index.position(text, 6, Encoding::kUtf16) == Position{1, 2});
  CHECK(index.offset(text, {0, 3}, Encoding::kUtf8) == 3);
  CHECK(index.offset(text, {1, 1}, Encoding::kUtf32) == 5);
}

TEST_CASE("ä is 2 bytes, 1 UTF-16 unit, 1 code point") {
  const std::string text = "\"ä\"";
  CHECK(at(text, 3, Encoding::kUtf8) == Position{0, 3});
  CHECK(at(text, 3, Encoding::kUtf16) == Position{0, 2});
  CHECK(at(text, 3, Encoding::kUtf32) == Position{0, 2});
  // Inside the character: its start.
  CHECK(at(text, 2, Encoding::kUtf8) == Position{0, 1});
  CHECK(at(text, 2, Encoding::kUtf16) == Position{0, 1});
  CHECK(offset_of(text, {0, 2}, Encoding::kUtf8) == 1);  // a UTF-8 column inside ä
  CHECK(offset_of(text, {0, 2}, Encoding::kUtf16) == 3);
}

TEST_CASE("漢字 are 3 bytes and 1 unit each") {
  const std::string text = "// 漢字\nx";
  CHECK(at(text, 6, Encoding::kUtf8) == Position{0, 6});
  CHECK(at(text, 6, Encoding::kUtf16) == Position{0, 4});
  CHECK(at(text, 9, Encoding::kUtf16) == Position{0, 5});
  CHECK(at(text, 9, Encoding::kUtf32) == Position{0, 5});
  CHECK(at(text, 7, Encoding::kUtf16) == Position{0, 4});  // inside 字
  CHECK(at(text, 8, Encoding::kUtf8) == Position{0, 6});
  CHECK(at(text, 11, Encoding::kUtf16) == Position{1, 1});
  CHECK(offset_of(text, {0, 4}, Encoding::kUtf16) == 6);
  CHECK(offset_of(text, {0, 5}, Encoding::kUtf32) == 9);
  CHECK(offset_of(text, {1, 0}, Encoding::kUtf16) == 10);
}

TEST_CASE("😀 is 4 bytes, 2 UTF-16 units (a surrogate pair), 1 code point") {
  const std::string text = "\"😀\"";
  CHECK(at(text, 5, Encoding::kUtf8) == Position{0, 5});
  CHECK(at(text, 5, Encoding::kUtf16) == Position{0, 3});
  CHECK(at(text, 5, Encoding::kUtf32) == Position{0, 2});
  for (uint32_t inside = 2; inside <= 4; ++inside) {
    CHECK(at(text, inside, Encoding::kUtf16) == Position{0, 1});
  }
  // UTF-16 column 2 is between the two surrogates: the emoji's start.
  CHECK(offset_of(text, {0, 2}, Encoding::kUtf16) == 1);
  CHECK(offset_of(text, {0, 3}, Encoding::kUtf16) == 5);
  CHECK(offset_of(text, {0, 2}, Encoding::kUtf32) == 5);
}

TEST_CASE("invalid UTF-8 counts one unit per byte, so every input maps") {
  const std::string lone =
      "\xFF\xFE"
      "A";
  for (Encoding e : kAllEncodings) {
    CHECK(at(lone, 1, e) == Position{0, 1});
    CHECK(at(lone, 2, e) == Position{0, 2});
    CHECK(offset_of(lone, {0, 2}, e) == 2);
  }
  const std::string truncated =
      "\xE6\xBC"
      "A";  // a 3-byte sequence missing its last byte
  CHECK(at(truncated, 1, Encoding::kUtf16) == Position{0, 1});
  CHECK(at(truncated, 1, Encoding::kUtf8) == Position{0, 1});
  CHECK(offset_of(truncated, {0, 1}, Encoding::kUtf16) == 1);
  CHECK(at("\xF0\x9F\x98", 3, Encoding::kUtf32) == Position{0, 3});      // emoji cut off at EOF
  CHECK(at("\x80\x80", 1, Encoding::kUtf8) == Position{0, 1});           // stray continuations
  CHECK(at("\xC0\xAF", 2, Encoding::kUtf16) == Position{0, 2});          // overlong
  CHECK(at("\xED\xA0\x80", 3, Encoding::kUtf16) == Position{0, 3});      // a surrogate
  CHECK(at("\xF4\x90\x80\x80", 4, Encoding::kUtf32) == Position{0, 4});  // above U+10FFFF
}

TEST_CASE("round trip offset -> position -> offset at every character boundary") {
  const std::vector<Piece> pieces = mixed_pieces();
  const std::string text = join(pieces);
  const LineIndex index(text);
  CHECK(index.line_count() == 3);
  for (Encoding e : kAllEncodings) {
    CAPTURE(static_cast<int>(e));
    uint32_t offset = 0;
    Position expected{0, 0};
    for (const Piece& piece : pieces) {
      CAPTURE(offset);
      CHECK(index.position(text, offset, e) == expected);
      CHECK(index.offset(text, expected, e) == offset);
      // Every byte inside a character maps to the character's start.
      for (uint32_t inside = 1; inside < piece.bytes.size(); ++inside) {
        CHECK(index.position(text, offset + inside, e) == expected);
      }
      offset += static_cast<uint32_t>(piece.bytes.size());
      const bool line_break = piece.bytes.back() == '\n';
      expected = line_break ? Position{expected.line + 1, 0}
                            : Position{expected.line, expected.column + width(piece, e)};
    }
    CHECK(index.position(text, offset, e) == expected);  // the end of the text
    CHECK(index.offset(text, expected, e) == offset);
  }
}

TEST_CASE("line lookup works on many lines") {
  std::string text;
  for (int i = 0; i < 100000; ++i) text += "ä\n";
  const LineIndex index(text);
  CHECK(index.line_count() == 100001);
  CHECK(index.position(text, 3 * 54321 + 2, Encoding::kUtf16) == Position{54321, 1});
  CHECK(index.offset(text, {99999, 1}, Encoding::kUtf32) == 3 * 99999 + 2);
  CHECK(index.line_start(100000) == 300000);
}

TEST_CASE("SourceFile and SourceManager positions use the index") {
  yagi::SourceManager sources;
  const yagi::FileId id = sources.add("a.y", "fluent f[String];\n  😀 x;\n");
  const yagi::SourceFile& file = sources.file(id);
  CHECK(file.position(25, Encoding::kUtf16) == Position{1, 5});
  CHECK(file.offset({1, 5}, Encoding::kUtf16) == 25);
  // 1-based line and byte column for `file:line:col` messages.
  CHECK(sources.start_of({id, {25, 26}}) == Position{2, 8});
}
