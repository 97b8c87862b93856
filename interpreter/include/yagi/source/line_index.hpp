#pragma once

// The one position mapper: byte offset <-> (line, column) with columns counted in UTF-8 code
// units (bytes), UTF-16 code units (the LSP default) or code points. Invalid UTF-8 counts one
// unit per byte, so every offset maps somewhere and no input can make it fail.

#include <cstdint>
#include <string_view>
#include <vector>

namespace yagi {

enum class Encoding { kUtf8, kUtf16, kUtf32 };

/// A 0-based line and a 0-based column in the units of some Encoding.
struct Position {
  uint32_t line = 0;
  uint32_t column = 0;
  friend bool operator==(const Position&, const Position&) = default;
};

/// Line starts of one text. It holds no reference to the text (so copies of its owner stay
/// valid); the text is passed to each query and must be the one the index was built from.
/// Lines end at LF; a CR before the LF belongs to the line break.
class LineIndex {
 public:
  LineIndex() = default;
  explicit LineIndex(std::string_view text);

  /// The position of a byte offset (clamped to the text). An offset inside a multi-byte
  /// character maps to that character's start.
  Position position(std::string_view text, uint32_t offset, Encoding encoding) const;

  /// The byte offset of a position. A column past the end of its line maps to the line's end
  /// (before its line break); a line past the last maps to the end of the text. A column in
  /// the middle of a UTF-16 surrogate pair maps to the character's start.
  uint32_t offset(std::string_view text, Position position, Encoding encoding) const;

  uint32_t line_count() const { return static_cast<uint32_t>(line_starts_.size()); }
  /// Byte offset where a 0-based line starts.
  uint32_t line_start(uint32_t line) const { return line_starts_.at(line); }

 private:
  std::vector<uint32_t> line_starts_{0};
};

}  // namespace yagi
