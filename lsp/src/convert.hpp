#pragma once

// Core byte ranges <-> LSP positions and ranges, in the negotiated encoding (via LineIndex).

#include <nlohmann/json.hpp>

#include "yagi/frontend/program.hpp"
#include "yagi/source/source.hpp"

namespace yagi::lsp {

using json = nlohmann::json;

json to_position(Position position);
json to_range(const SourceFile& file, ByteRange range, Encoding encoding);
json to_range(const LineIndex& lines, std::string_view text, ByteRange range, Encoding encoding);
/// A Location {uri, range} for a range anywhere in the program.
json to_location(const frontend::Program& program, const SourceRange& range, Encoding encoding);
/// An LSP Position object (throws json::exception, i.e. InvalidParams, when malformed).
Position from_position(const json& position);

}  // namespace yagi::lsp
