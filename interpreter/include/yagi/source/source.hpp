#pragma once

// Source files and ranges. Every AST node and every diagnostic points into a SourceFile by a
// byte range; line/column positions are derived on demand by the file's LineIndex, in the
// encoding a client asks for.

#include <cstdint>
#include <deque>
#include <string>
#include <string_view>

#include "yagi/source/line_index.hpp"

namespace yagi {

/// Index of a file in its SourceManager. Stable for the manager's lifetime.
using FileId = uint32_t;
inline constexpr FileId kNoFile = UINT32_MAX;

/// Half-open byte range [begin, end) in one file.
struct ByteRange {
  uint32_t begin = 0;
  uint32_t end = 0;
  friend bool operator==(const ByteRange&, const ByteRange&) = default;
  bool contains(uint32_t offset) const { return begin <= offset && offset < end; }
};

struct SourceRange {
  FileId file = kNoFile;
  ByteRange bytes;
  friend bool operator==(const SourceRange&, const SourceRange&) = default;
  bool valid() const { return file != kNoFile; }
};

/// A file's path (as the user or the including file named it, made absolute where possible)
/// and its text, with a line index built once.
struct SourceFile {
  FileId id = kNoFile;
  std::string path;
  std::string text;
  LineIndex lines;

  std::string_view slice(ByteRange range) const;
  Position position(uint32_t offset, Encoding encoding) const {
    return lines.position(text, offset, encoding);
  }
  uint32_t offset(Position position, Encoding encoding) const {
    return lines.offset(text, position, encoding);
  }
};

/// Owns every source file of a program (the root file and everything it includes).
class SourceManager {
 public:
  /// Adds a file; its id is its position. References to earlier files stay valid.
  FileId add(std::string path, std::string text);

  const SourceFile& file(FileId id) const { return files_.at(id); }
  size_t size() const { return files_.size(); }

  /// 1-based line and column (UTF-8 code units, i.e. bytes, plus one) of a range's start, as
  /// printed in `file:line:col` messages.
  Position start_of(const SourceRange& range) const;
  Position end_of(const SourceRange& range) const;

 private:
  std::deque<SourceFile> files_;  // deque: adding never moves the files already there
};

}  // namespace yagi
