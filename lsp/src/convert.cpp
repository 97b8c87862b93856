#include "convert.hpp"

#include "uri.hpp"

namespace yagi::lsp {

json to_position(Position position) {
  return json{{"line", position.line}, {"character", position.column}};
}

json to_range(const LineIndex& lines, std::string_view text, ByteRange range, Encoding encoding) {
  return json{{"start", to_position(lines.position(text, range.begin, encoding))},
              {"end", to_position(lines.position(text, range.end, encoding))}};
}

json to_range(const SourceFile& file, ByteRange range, Encoding encoding) {
  return to_range(file.lines, file.text, range, encoding);
}

json to_location(const frontend::Program& program, const SourceRange& range, Encoding encoding) {
  const SourceFile& file = program.sources.file(range.file);
  return json{{"uri", uri_of_path(file.path)}, {"range", to_range(file, range.bytes, encoding)}};
}

Position from_position(const json& position) {
  return Position{position.at("line").get<uint32_t>(), position.at("character").get<uint32_t>()};
}

}  // namespace yagi::lsp
