#pragma once

// The linter's entry point, usable by the CLI and the language server alike: lint a program
// the core has loaded and analysed, get back every diagnostic (the core's and the rules'),
// each with its rule name and, where the rule can fix it, a fix marked safe or unsafe.

#include <optional>
#include <string>
#include <vector>

#include "yagi/diagnostics/diagnostic.hpp"
#include "yagi/frontend/program.hpp"
#include "yagi/lint/config.hpp"
#include "yagi/lint/rule.hpp"
#include "yagi/sema/model.hpp"

namespace yagi::lint {

struct Finding {
  /// The core's diagnostic type: code, severity, range, message, related, fix.
  Diagnostic diagnostic;
  /// The kebab-case rule name ("unused-action"; for core codes the core's name).
  std::string rule;
  /// Set when diagnostic.fix is.
  std::optional<Applicability> applicability;
  /// From the core (`yagi check`), not from a lint rule.
  bool core = false;
  bool program_scoped = false;
};

struct LintResult {
  /// Sorted by file, position and code.
  std::vector<Finding> findings;
  bool has_errors() const;
};

/// Lints `program`. `core_diagnostics` are the loader's and the checker's diagnostics
/// (program.diagnostics plus what sema::analyze reported); they are all included, errors
/// unconditionally. `config` decides which rules run, their levels, per-file ignores.
LintResult lint(const frontend::Program& program, const sema::SemanticModel& model,
                const DiagnosticList& core_diagnostics, const LintConfig& config);

/// Loads, analyses and lints the program rooted at `path`; `loaded` is false (and `error`
/// says why) when the root file cannot be read.
struct LintedProgram {
  frontend::Program program;
  LintResult result;
};
LintedProgram lint_file(const std::string& path, frontend::SourceLoader& loader,
                        const LintConfig& config);

}  // namespace yagi::lint
