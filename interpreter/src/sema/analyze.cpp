#include "analyzer.hpp"

namespace yagi::sema {

SemanticModel analyze(const frontend::Program& program, DiagnosticList& out) {
  Analysis analysis(program, out);
  collect_declarations(analysis);
  resolve_program(analysis);
  check_search_blocks(analysis);
  return std::move(analysis.model);
}

}  // namespace yagi::sema
