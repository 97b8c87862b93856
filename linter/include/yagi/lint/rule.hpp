#pragma once

// What a lint rule is: a stable code, a kebab-case name, a default level, a one-line summary
// and a check that reports findings. Rules never parse or resolve names themselves; they read
// the program's AST and the core's semantic model (through RuleContext).

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "yagi/diagnostics/diagnostic.hpp"
#include "yagi/frontend/program.hpp"
#include "yagi/sema/model.hpp"

namespace yagi::lint {

/// A rule's configured level. kOff disables the rule; the others map to a Severity.
enum class Level { kOff, kInfo, kWarning, kError };

const char* level_name(Level level);
std::optional<Level> parse_level(std::string_view text);
Severity to_severity(Level level);

/// Codes are grouped by the hundreds digit (docs/linting.md, "Codes").
enum class Category { kDomains, kSearch, kNames, kEffects, kStyle, kSuppressions };

const char* category_name(Category category);

/// Whether applying a fix keeps the program's meaning exactly (kSafe) or may change it.
enum class Applicability { kSafe, kUnsafe };

const char* applicability_name(Applicability applicability);

struct RuleInfo {
  std::string_view code;  // "L101"
  std::string_view name;  // "argument-outside-domain"
  Level default_level;
  Category category;
  std::string_view summary;
  /// The kinds of fix the rule can offer ("", "safe", "unsafe", "safe/unsafe"), for docs.
  std::string_view fixes;
  /// The finding depends on what the rest of the program does with a declaration (unused,
  /// never written, ...). For a file shared by several programs, such a finding is reported
  /// only if every program linted with it agrees (docs/linting.md, "Shared files").
  bool program_scoped = false;
};

struct Finding;
class ProgramFacts;

/// Rule options set in the configuration (`[options]`).
struct RuleOptions {
  /// L103: the largest number of tuples one `_` expansion may stand for.
  uint64_t max_expansion = 10000;
};

/// What a rule sees: the program, the core's resolution of it, shared derived facts.
struct RuleContext {
  const frontend::Program& program;
  const sema::SemanticModel& model;
  const ProgramFacts& facts;
  const RuleOptions& options;

  std::string_view text(const SourceRange& range) const;
  /// "12:3", or "lib.y:12:3" for a range outside the root file.
  std::string where(const SourceRange& range) const;
};

/// Collects a rule's findings; the caller fills in code, name and severity.
class Reporter {
 public:
  Finding& report(SourceRange range, std::string message);
  std::vector<Finding>& findings() { return findings_; }

 private:
  std::vector<Finding> findings_;
};

class Rule {
 public:
  virtual ~Rule() = default;
  virtual const RuleInfo& info() const = 0;
  virtual void check(const RuleContext& context, Reporter& out) const = 0;
};

}  // namespace yagi::lint
