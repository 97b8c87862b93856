#pragma once

// Output formats: text (one line per finding, like `yagi check`), json (the objects of
// `yagi check --format json` plus `rule` and `fix`), sarif (2.1.0, for code-scanning upload),
// github (workflow-command annotations), and the per-rule statistics table.

#include <ostream>
#include <vector>

#include "record.hpp"

namespace yagi::lint::cli {

void write_text(std::ostream& out, const std::vector<Record>& records);
void write_json(std::ostream& out, const std::vector<Record>& records);
void write_sarif(std::ostream& out, const std::vector<Record>& records);
void write_github(std::ostream& out, const std::vector<Record>& records);
void write_statistics(std::ostream& out, const std::vector<Record>& records);
/// `--list-rules`: code, name, default level, fixes, summary.
void write_rule_list(std::ostream& out);

}  // namespace yagi::lint::cli
