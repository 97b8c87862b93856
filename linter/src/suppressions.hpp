#pragma once

// Inline suppression comments (docs/linting.md, "Suppressions"):
//
//   // yagi-lint: disable-next-line CODE[, CODE...] [-- reason]
//   // yagi-lint: disable-line CODE...      (the comment's own line)
//   // yagi-lint: disable CODE...   ...   // yagi-lint: enable CODE...
//   // yagi-lint: disable-file CODE...
//
// CODE is a rule code or name (or W001, the core's one warning). Without codes a directive
// covers every lint rule. Core errors cannot be suppressed. Directives that suppress nothing
// are reported as L901, malformed ones and unknown codes as L902.

#include <string>
#include <vector>

#include "yagi/frontend/program.hpp"
#include "yagi/lint/lint.hpp"

namespace yagi::lint {

class Suppressions {
 public:
  /// Finds every directive in the files of `program`; malformed ones become L902 findings.
  Suppressions(const frontend::Program& program, std::vector<Finding>& invalid);

  /// Whether a directive covers `finding`; marks that directive as used.
  bool suppresses(const Finding& finding);

  /// L901 findings for directives (or codes of directives) that suppressed nothing.
  void report_unused(std::vector<Finding>& out) const;

 private:
  enum class Kind { kNextLine, kLine, kRange, kFile };
  struct Entry {
    std::string code;         // "" = every lint rule
    uint32_t first_line = 0;  // 0-based lines covered, inclusive
    uint32_t last_line = 0;
    bool used = false;
  };
  struct Directive {
    Kind kind;
    SourceRange comment;
    std::vector<Entry> entries;
  };

  void parse(const frontend::Program& program, FileId file, std::vector<Finding>& invalid);

  const frontend::Program& program_;
  std::vector<Directive> directives_;
};

}  // namespace yagi::lint
