// The lint pipeline: the core's diagnostics, then every enabled rule, then per-file ignores,
// then inline suppressions (and the findings about suppressions themselves).

#include "yagi/lint/lint.hpp"

#include <algorithm>

#include "facts.hpp"
#include "suppressions.hpp"
#include "yagi/diagnostics/codes.hpp"
#include "yagi/lint/registry.hpp"

namespace yagi::lint {

bool LintResult::has_errors() const {
  return std::any_of(findings.begin(), findings.end(),
                     [](const Finding& f) { return f.diagnostic.severity == Severity::kError; });
}

namespace {

const CodeInfo* core_info(std::string_view code) {
  for (const CodeInfo& info : all_codes()) {
    if (info.code == code) return &info;
  }
  return nullptr;
}

Level level_of(Severity severity) {
  switch (severity) {
    case Severity::kError:
      return Level::kError;
    case Severity::kWarning:
      return Level::kWarning;
    default:
      return Level::kInfo;
  }
}

/// Fills in a rule's identity and configured severity; false when the rule is off.
bool stamp(Finding& f, const RuleInfo& info, const LintConfig& config) {
  const Level level = config.level(info.code, info.default_level);
  if (level == Level::kOff) return false;
  f.diagnostic.code = std::string(info.code);
  f.diagnostic.severity = to_severity(level);
  f.rule = std::string(info.name);
  f.program_scoped = f.program_scoped || info.program_scoped;  // a rule may mark one finding
  if (!f.diagnostic.fix) f.applicability.reset();
  return true;
}

const std::string& path_of(const frontend::Program& program, const Finding& f) {
  static const std::string kNone;
  if (!f.diagnostic.range.valid()) return kNone;
  return program.sources.file(f.diagnostic.range.file).path;
}

}  // namespace

LintResult lint(const frontend::Program& program, const sema::SemanticModel& model,
                const DiagnosticList& core_diagnostics, const LintConfig& config) {
  std::vector<Finding> found;
  for (const Diagnostic& d : core_diagnostics.all()) {
    Finding f;
    f.diagnostic = d;
    f.core = true;
    const CodeInfo* info = core_info(d.code);
    f.rule = info ? std::string(info->name) : d.code;
    if (d.severity != Severity::kError) {
      // Core warnings are configurable like rules; core errors never are.
      const Level level = config.level(d.code, level_of(d.severity));
      if (level == Level::kOff) continue;
      f.diagnostic.severity = to_severity(level);
    }
    found.push_back(std::move(f));
  }

  const ProgramFacts facts(program, model);
  const RuleContext context{program, model, facts, config.options};
  for (const Rule* rule : all_rules()) {
    const RuleInfo& info = rule->info();
    if (config.level(info.code, info.default_level) == Level::kOff) continue;
    Reporter reporter;
    rule->check(context, reporter);
    for (Finding& f : reporter.findings()) {
      if (stamp(f, info, config)) found.push_back(std::move(f));
    }
  }

  std::vector<Finding> kept;
  for (Finding& f : found) {
    const bool core_error = f.core && f.diagnostic.severity == Severity::kError;
    if (!core_error && config.ignored_in_file(f.diagnostic.code, path_of(program, f))) continue;
    kept.push_back(std::move(f));
  }

  std::vector<Finding> about_suppressions;
  Suppressions suppressions(program, about_suppressions);
  std::vector<Finding> reported;
  for (Finding& f : kept) {
    if (!suppressions.suppresses(f)) reported.push_back(std::move(f));
  }
  suppressions.report_unused(about_suppressions);
  for (Finding& f : about_suppressions) {
    if (!stamp(f, find_rule(f.diagnostic.code)->info(), config)) continue;
    if (config.ignored_in_file(f.diagnostic.code, path_of(program, f))) continue;
    reported.push_back(std::move(f));
  }

  std::stable_sort(reported.begin(), reported.end(), [](const Finding& a, const Finding& b) {
    const auto& x = a.diagnostic.range;
    const auto& y = b.diagnostic.range;
    return std::tie(x.file, x.bytes.begin, a.diagnostic.code) <
           std::tie(y.file, y.bytes.begin, b.diagnostic.code);
  });
  return LintResult{std::move(reported)};
}

LintedProgram lint_file(const std::string& path, frontend::SourceLoader& loader,
                        const LintConfig& config) {
  LintedProgram out{frontend::load_program(path, loader), {}};
  if (!out.program.loaded) return out;
  DiagnosticList core = out.program.diagnostics;
  const sema::SemanticModel model = sema::analyze(out.program, core);
  out.result = lint(out.program, model, core, config);
  return out;
}

}  // namespace yagi::lint
