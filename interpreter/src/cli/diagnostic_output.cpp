#include "diagnostic_output.hpp"

namespace yagi::cli {

std::vector<LocatedDiagnostic> locate(const SourceManager& sources, const DiagnosticList& list) {
  std::vector<LocatedDiagnostic> out;
  for (const Diagnostic& d : list.all()) {
    if (!d.range.valid()) continue;
    out.push_back(
        {sources.file(d.range.file).path, sources.start_of(d.range), sources.end_of(d.range), &d});
  }
  return out;
}

void print_text(std::ostream& out, const LocatedDiagnostic& d) {
  out << d.file << ":" << d.start.line << ":" << d.start.column << ": "
      << severity_name(d.diagnostic->severity) << ": " << d.diagnostic->message << " ["
      << d.diagnostic->code << "]\n";
}

nlohmann::json to_json(const LocatedDiagnostic& d) {
  return {{"file", d.file},
          {"line", d.start.line},
          {"column", d.start.column},
          {"endLine", d.end.line},
          {"endColumn", d.end.column},
          {"severity", severity_name(d.diagnostic->severity)},
          {"code", d.diagnostic->code},
          {"message", d.diagnostic->message}};
}

std::string where(const SourceManager& sources, const SourceRange& range) {
  if (!range.valid()) return "?";
  const Position p = sources.start_of(range);
  return sources.file(range.file).path + ":" + std::to_string(p.line) + ":" +
         std::to_string(p.column);
}

void print_failure(std::ostream& out, const SourceManager& sources,
                   const runtime::Failure& failure) {
  out << where(sources, failure.range) << ": run failed: " << failure.message << "\n";
  for (const runtime::StackFrame& frame : failure.stack) {
    out << "  in " << frame.description;
    if (frame.call_site.valid()) out << ", called at " << where(sources, frame.call_site);
    out << "\n";
  }
}

}  // namespace yagi::cli
