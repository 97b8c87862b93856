#include "yagi/source/line_index.hpp"

#include <algorithm>

// Lines end at LF only. A lone CR (old Mac line ends) is an ordinary character of its line:
// the grammar treats it as whitespace, and counting it as a break would make this index
// disagree with tree-sitter's row numbers, which also break at LF only.

namespace yagi {

namespace {

bool is_continuation(unsigned char byte) { return (byte & 0xC0U) == 0x80U; }

// Length of the well-formed UTF-8 sequence starting at `at` (1 to 4), or 0 when the bytes there
// are not one (an invalid lead byte, a missing or bad continuation, an overlong form, a
// surrogate or a value above U+10FFFF). Callers count such a byte as a one-unit character.
uint32_t sequence_length(std::string_view text, size_t at) {
  const auto lead = static_cast<unsigned char>(text[at]);
  if (lead < 0x80U) return 1;
  uint32_t length = 0;
  unsigned char low = 0x80U;   // the allowed range of the second byte, which is where
  unsigned char high = 0xBFU;  // overlongs, surrogates and too-large values are excluded
  if (lead >= 0xC2U && lead <= 0xDFU) {
    length = 2;
  } else if (lead >= 0xE0U && lead <= 0xEFU) {
    length = 3;
    if (lead == 0xE0U) low = 0xA0U;
    if (lead == 0xEDU) high = 0x9FU;
  } else if (lead >= 0xF0U && lead <= 0xF4U) {
    length = 4;
    if (lead == 0xF0U) low = 0x90U;
    if (lead == 0xF4U) high = 0x8FU;
  } else {
    return 0;
  }
  if (at + length > text.size()) return 0;
  const auto second = static_cast<unsigned char>(text[at + 1]);
  if (second < low || second > high) return 0;
  for (uint32_t i = 2; i < length; ++i) {
    if (!is_continuation(static_cast<unsigned char>(text[at + i]))) return 0;
  }
  return length;
}

// One character as the index sees it: its byte length and its width in the given encoding.
struct Char {
  uint32_t bytes;
  uint32_t units;
};

Char char_at(std::string_view text, size_t at, Encoding encoding) {
  const uint32_t length = sequence_length(text, at);
  if (length == 0) return {1, 1};  // an invalid byte: one unit in every encoding
  switch (encoding) {
    case Encoding::kUtf8:
      return {length, length};
    case Encoding::kUtf16:
      return {length, length == 4 ? 2U : 1U};
    case Encoding::kUtf32:
      return {length, 1};
  }
  return {length, 1};
}

// The start of the character containing `offset`. Only a continuation byte can be inside a
// character, and only if a valid sequence starting at most three bytes earlier covers it; any
// other byte is always where a forward scan would start a character. This keeps the UTF-8
// column an O(1) computation, even on a very long line.
uint32_t snap_to_char_start(std::string_view text, uint32_t offset) {
  for (uint32_t back = 1; back <= 3 && back <= offset; ++back) {
    const uint32_t start = offset - back;
    const auto byte = static_cast<unsigned char>(text[start]);
    if (is_continuation(byte)) continue;
    return sequence_length(text, start) > back ? start : offset;
  }
  return offset;
}

}  // namespace

LineIndex::LineIndex(std::string_view text) {
  for (size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\n') line_starts_.push_back(static_cast<uint32_t>(i + 1));
  }
}

namespace {

// Byte offset where the content of the line [start, next_start) ends: before its LF, and
// before a CR that directly precedes that LF.
uint32_t content_end(std::string_view text, uint32_t start, uint32_t next_start) {
  uint32_t end = next_start;
  if (end > start && text[end - 1] == '\n') --end;
  if (end > start && end < next_start && text[end - 1] == '\r') --end;
  return end;
}

}  // namespace

Position LineIndex::position(std::string_view text, uint32_t offset, Encoding encoding) const {
  offset = std::min(offset, static_cast<uint32_t>(text.size()));
  const auto after = std::upper_bound(line_starts_.begin(), line_starts_.end(), offset);
  const auto line = static_cast<uint32_t>(after - line_starts_.begin() - 1);
  const uint32_t start = line_starts_[line];
  const uint32_t next =
      line + 1 < line_count() ? line_starts_[line + 1] : static_cast<uint32_t>(text.size());
  // An offset inside the line break (between CR and LF) belongs to the line's end.
  offset = snap_to_char_start(text, std::min(offset, content_end(text, start, next)));
  if (encoding == Encoding::kUtf8) return {line, offset - start};
  uint32_t column = 0;
  for (uint32_t at = start; at < offset;) {
    const Char c = char_at(text, at, encoding);
    at += c.bytes;
    column += c.units;
  }
  return {line, column};
}

uint32_t LineIndex::offset(std::string_view text, Position position, Encoding encoding) const {
  const auto size = static_cast<uint32_t>(text.size());
  if (position.line >= line_count()) return size;
  const uint32_t start = std::min(line_starts_[position.line], size);
  const uint32_t next = position.line + 1 < line_count() ? line_starts_[position.line + 1] : size;
  const uint32_t end = content_end(text, start, next);
  if (encoding == Encoding::kUtf8) {
    const uint32_t wanted = start + std::min(position.column, end - start);
    return snap_to_char_start(text, wanted);
  }
  uint32_t column = 0;
  uint32_t at = start;
  while (at < end) {
    const Char c = char_at(text, at, encoding);
    // A column inside this character (the second half of a surrogate pair) maps to its start.
    if (column + c.units > position.column) break;
    column += c.units;
    at += c.bytes;
  }
  return at;
}

}  // namespace yagi
