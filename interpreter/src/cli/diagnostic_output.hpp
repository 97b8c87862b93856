#pragma once

// How the command line prints diagnostics: `file:line:col: severity: message [code]`, or as
// JSON objects with 1-based positions; and run failures with their call stack. Shared by
// `yagi check`, `yagi run` and `yagi console`.

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "yagi/diagnostics/diagnostic.hpp"
#include "yagi/runtime/interpreter.hpp"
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

/// `file:line:col` of a range's start, "?" for no range.
std::string where(const SourceManager& sources, const SourceRange& range);
/// `file:line:col: run failed: message`, then one `  in proc p(), called at ...` per frame.
void print_failure(std::ostream& out, const SourceManager& sources,
                   const runtime::Failure& failure);

}  // namespace yagi::cli
