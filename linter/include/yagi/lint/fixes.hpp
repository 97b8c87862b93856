#pragma once

// Applying fixes. A fix is a set of text edits on one program's files; fixes whose edits
// overlap one already taken wait for the next pass. fix_program() lints, applies, re-parses
// and repeats (at most `max_passes` times) and never returns text with syntax errors: a pass
// whose result does not parse, or has more core errors than before, is thrown away.

#include <map>
#include <string>
#include <vector>

#include "yagi/lint/lint.hpp"

namespace yagi::lint {

/// Applies `edits` (non-overlapping, any order) to `text`.
std::string apply_edits(const std::string& text, std::vector<TextEdit> edits);

struct FixPass {
  /// New text by file path, for files that changed.
  std::map<std::string, std::string> texts;
  size_t applied = 0;
};

/// The fixes of `findings` that may be applied (safe ones; unsafe ones too if asked), as new
/// file texts. Overlapping fixes are left for a later pass.
FixPass apply_fixes(const frontend::Program& program, const std::vector<Finding>& findings,
                    bool include_unsafe);

struct FixResult {
  /// Original and fixed text of every file that changed, by path.
  std::map<std::string, std::string> original;
  std::map<std::string, std::string> fixed;
  size_t applied = 0;
  /// Non-empty when fixing stopped early: the program has syntax errors, or a pass would
  /// have produced a program that does not parse.
  std::string stopped;
  /// The lint of the final text.
  LintResult result;
};

FixResult fix_program(const std::string& root, frontend::SourceLoader& loader,
                      const LintConfig& config, bool include_unsafe, int max_passes = 10);

/// A unified diff (`--- a/PATH`, `+++ b/PATH`, 3 lines of context) of two texts; empty if
/// they are equal.
std::string unified_diff(const std::string& path, const std::string& before,
                         const std::string& after);

}  // namespace yagi::lint
