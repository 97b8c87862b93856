#pragma once

// A finding taken out of its program: paths and positions resolved, so programs can be freed
// and findings from several programs merged, deduplicated and printed in any format.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "yagi/lint/lint.hpp"

namespace yagi::lint::cli {

/// 1-based line and column; columns in bytes (text, JSON, GitHub) and in UTF-16 code units
/// (SARIF's default column kind).
struct Where {
  uint32_t line = 1;
  uint32_t column = 1;
  uint32_t column16 = 1;
};

struct EditRecord {
  Where start, end;
  std::string new_text;
};

struct Record {
  std::string path;     // absolute
  std::string display;  // relative to the working directory when inside it
  Where start, end;
  Severity severity = Severity::kError;
  std::string code, rule, message;
  std::optional<std::string> fix_title;
  std::optional<Applicability> applicability;
  std::vector<EditRecord> edits;
  bool program_scoped = false;
  std::string line_text;  // the source line of `start`, for SARIF fingerprints
};

Record to_record(const frontend::Program& program, const Finding& finding);

/// `path` relative to the working directory if it lies inside it, else unchanged.
std::string display_path(const std::string& path);

}  // namespace yagi::lint::cli
