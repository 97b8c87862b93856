#include "util.hpp"

namespace yagi::lint {

std::string quoted(std::string_view text) { return "`" + std::string(text) + "`"; }

SourceRange deletion_range(const frontend::Program& program, SourceRange range) {
  const std::string& text = program.sources.file(range.file).text;
  uint32_t begin = range.bytes.begin;
  uint32_t end = range.bytes.end;
  while (begin > 0 && (text[begin - 1] == ' ' || text[begin - 1] == '\t')) --begin;
  uint32_t after = end;
  while (after < text.size() &&
         (text[after] == ' ' || text[after] == '\t' || text[after] == '\r')) {
    ++after;
  }
  const bool line_starts = begin == 0 || text[begin - 1] == '\n';
  const bool line_ends = after == text.size() || text[after] == '\n';
  if (line_starts && line_ends) {
    // Alone on its line: the line goes, break included, so no blank line is left behind.
    end = after < text.size() ? after + 1 : after;
    return {range.file, {begin, end}};
  }
  return {range.file, {begin, end}};
}

const char* variable_kind_name(sema::SymbolKind kind) {
  switch (kind) {
    case sema::SymbolKind::kParameter:
      return "parameter";
    case sema::SymbolKind::kExternal:
      return "external variable";
    case sema::SymbolKind::kLocal:
      return "local variable";
    case sema::SymbolKind::kGlobal:
      return "global variable";
    case sema::SymbolKind::kBinder:
      return "pattern variable";
    default:
      return "name";
  }
}

}  // namespace yagi::lint
