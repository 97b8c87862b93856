#include "yagi/source/source.hpp"

namespace yagi {

std::string_view SourceFile::slice(ByteRange range) const {
  const size_t begin = std::min<size_t>(range.begin, text.size());
  const size_t end = std::min<size_t>(std::max(range.begin, range.end), text.size());
  return std::string_view(text).substr(begin, end - begin);
}

FileId SourceManager::add(std::string path, std::string text) {
  const auto id = static_cast<FileId>(files_.size());
  SourceFile& file = files_.emplace_back();
  file.id = id;
  file.path = std::move(path);
  file.text = std::move(text);
  file.lines = LineIndex(file.text);
  return id;
}

Position SourceManager::start_of(const SourceRange& range) const {
  Position p = file(range.file).position(range.bytes.begin, Encoding::kUtf8);
  return {p.line + 1, p.column + 1};
}

Position SourceManager::end_of(const SourceRange& range) const {
  Position p = file(range.file).position(range.bytes.end, Encoding::kUtf8);
  return {p.line + 1, p.column + 1};
}

}  // namespace yagi
