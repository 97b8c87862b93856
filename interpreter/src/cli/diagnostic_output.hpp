#pragma once

// How the command line prints diagnostics: `file:line:col: severity: message [code]`, or as
// JSON objects with 1-based positions. Shared by `yagi check` and `yagi run`.

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "yagi/diagnostics/diagnostic.hpp"
#include "yagi/source/source.hpp"

namespace yagi::cli {

struct LocatedDiagnostic {
  std::string file;
  Position start;  // 1-based line and column (UTF-8 bytes)
  Position end;
  const Diagnostic* diagnostic;
};

std::vector<LocatedDiagnostic> locate(const SourceManager& sources, const DiagnosticList& list);
void print_text(std::ostream& out, const LocatedDiagnostic& d);
nlohmann::json to_json(const LocatedDiagnostic& d);

}  // namespace yagi::cli
