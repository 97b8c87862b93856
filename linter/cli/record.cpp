#include "record.hpp"

#include <filesystem>

namespace fs = std::filesystem;

namespace yagi::lint::cli {

namespace {

Where where(const SourceFile& file, uint32_t offset) {
  const Position p8 = file.position(offset, Encoding::kUtf8);
  const Position p16 = file.position(offset, Encoding::kUtf16);
  return {p8.line + 1, p8.column + 1, p16.column + 1};
}

}  // namespace

std::string display_path(const std::string& path) {
  std::error_code ec;
  const fs::path cwd = fs::current_path(ec);
  if (ec) return path;
  const fs::path rel = fs::path(path).lexically_relative(cwd);
  if (rel.empty() || rel.native().rfind("..", 0) == 0) return path;
  return rel.generic_string();
}

Record to_record(const frontend::Program& program, const Finding& finding) {
  Record r;
  const Diagnostic& d = finding.diagnostic;
  r.severity = d.severity;
  r.code = d.code;
  r.rule = finding.rule;
  r.message = d.message;
  r.program_scoped = finding.program_scoped;
  if (d.range.valid()) {
    const SourceFile& file = program.sources.file(d.range.file);
    r.path = file.path;
    r.display = display_path(file.path);
    r.start = where(file, d.range.bytes.begin);
    r.end = where(file, d.range.bytes.end);
    const uint32_t line_begin = file.lines.line_start(r.start.line - 1);
    const size_t line_end = file.text.find('\n', line_begin);
    r.line_text = file.text.substr(
        line_begin, line_end == std::string::npos ? std::string::npos : line_end - line_begin);
  }
  if (d.fix && finding.applicability) {
    r.fix_title = d.fix->title;
    r.applicability = finding.applicability;
    for (const TextEdit& e : d.fix->edits) {
      const SourceFile& file = program.sources.file(e.range.file);
      r.edits.push_back(
          {where(file, e.range.bytes.begin), where(file, e.range.bytes.end), e.new_text});
    }
  }
  return r;
}

}  // namespace yagi::lint::cli
