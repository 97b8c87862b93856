#include <set>
#include <utility>

#include "analyzer.hpp"

namespace yagi::sema {

SemanticModel analyze(const frontend::Program& program, DiagnosticList& out) {
  DiagnosticList found;
  Analysis analysis(program, found);
  collect_declarations(analysis);
  resolve_program(analysis);
  check_search_blocks(analysis);
  // No cascades: a line with a syntax error gets no semantic diagnostic on top; what the
  // parser recovered there is guesswork.
  std::set<std::pair<FileId, uint32_t>> broken_lines;
  for (const Diagnostic& d : program.diagnostics.all()) {
    if (is_syntax_code(d.code)) {
      broken_lines.emplace(d.range.file, program.sources.start_of(d.range).line);
    }
  }
  for (const Diagnostic& d : found.all()) {
    if (broken_lines.count({d.range.file, program.sources.start_of(d.range).line}) == 0) {
      out.all().push_back(d);
    }
  }
  return std::move(analysis.model);
}

}  // namespace yagi::sema
