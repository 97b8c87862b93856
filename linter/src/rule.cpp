#include "yagi/lint/rule.hpp"

#include "yagi/lint/lint.hpp"

namespace yagi::lint {

const char* level_name(Level level) {
  switch (level) {
    case Level::kOff:
      return "off";
    case Level::kInfo:
      return "info";
    case Level::kWarning:
      return "warning";
    case Level::kError:
      return "error";
  }
  return "off";
}

std::optional<Level> parse_level(std::string_view text) {
  for (Level level : {Level::kOff, Level::kInfo, Level::kWarning, Level::kError}) {
    if (text == level_name(level)) return level;
  }
  return std::nullopt;
}

Severity to_severity(Level level) {
  switch (level) {
    case Level::kError:
      return Severity::kError;
    case Level::kWarning:
      return Severity::kWarning;
    default:
      return Severity::kInfo;
  }
}

const char* category_name(Category category) {
  switch (category) {
    case Category::kDomains:
      return "fluent domains";
    case Category::kSearch:
      return "search safety";
    case Category::kNames:
      return "names";
    case Category::kEffects:
      return "effects and facts";
    case Category::kStyle:
      return "style";
    case Category::kSuppressions:
      return "suppression comments";
  }
  return "";
}

const char* applicability_name(Applicability applicability) {
  return applicability == Applicability::kSafe ? "safe" : "unsafe";
}

std::string_view RuleContext::text(const SourceRange& range) const {
  if (!range.valid()) return {};
  return program.sources.file(range.file).slice(range.bytes);
}

std::string RuleContext::where(const SourceRange& range) const {
  if (!range.valid()) return "?";
  const Position p = program.sources.start_of(range);
  std::string at = std::to_string(p.line) + ":" + std::to_string(p.column);
  if (range.file != 0) {
    const std::string& path = program.sources.file(range.file).path;
    const size_t slash = path.find_last_of('/');
    at = (slash == std::string::npos ? path : path.substr(slash + 1)) + ":" + at;
  }
  return at;
}

Finding& Reporter::report(SourceRange range, std::string message) {
  Finding& f = findings_.emplace_back();
  f.diagnostic.range = range;
  f.diagnostic.message = std::move(message);
  return f;
}

}  // namespace yagi::lint
