#include "gitignore.hpp"

namespace yagi::lsp {
namespace {

/// Matches a `[...]` class at the start of `pattern` against `c`. Returns the length of the
/// class in the pattern (0 when it is not a well-formed class, so `[` is a literal).
size_t match_class(std::string_view pattern, char c, bool& matched) {
  size_t i = 1;
  bool negate = false;
  if (i < pattern.size() && (pattern[i] == '!' || pattern[i] == '^')) {
    negate = true;
    ++i;
  }
  bool any = false;
  bool first = true;
  while (i < pattern.size() && (pattern[i] != ']' || first)) {
    first = false;
    char low = pattern[i];
    if (low == '\\' && i + 1 < pattern.size()) low = pattern[++i];
    char high = low;
    if (i + 2 < pattern.size() && pattern[i + 1] == '-' && pattern[i + 2] != ']') {
      high = pattern[i + 2];
      if (high == '\\' && i + 3 < pattern.size()) {
        high = pattern[i + 3];
        ++i;
      }
      i += 2;
    }
    if (low <= c && c <= high) any = true;
    ++i;
  }
  if (i >= pattern.size()) return 0;  // no closing `]`
  matched = c != '/' && (any != negate);
  return i + 1;
}

/// `segment_start`: `p` starts a path segment, so a `**` there is a whole segment.
bool match(std::string_view p, std::string_view t, bool segment_start) {
  while (!p.empty()) {
    if (segment_start && p.substr(0, 2) == "**" && (p.size() == 2 || p[2] == '/')) {
      if (p.size() == 2) return true;  // a trailing `**`: everything below
      const std::string_view rest = p.substr(3);
      if (match(rest, t, true)) return true;  // zero segments
      for (size_t i = 0; i < t.size(); ++i) {
        if (t[i] == '/' && match(rest, t.substr(i + 1), true)) return true;
      }
      return false;
    }
    segment_start = false;
    switch (p[0]) {
      case '*': {
        while (!p.empty() && p[0] == '*') p.remove_prefix(1);  // `**` inside a segment is `*`
        for (size_t i = 0;; ++i) {
          if (match(p, t.substr(i), false)) return true;
          if (i >= t.size() || t[i] == '/') return false;
        }
      }
      case '?':
        if (t.empty() || t[0] == '/') return false;
        p.remove_prefix(1);
        t.remove_prefix(1);
        continue;
      case '[': {
        if (t.empty()) return false;
        bool matched = false;
        const size_t length = match_class(p, t[0], matched);
        if (length > 0) {
          if (!matched) return false;
          p.remove_prefix(length);
          t.remove_prefix(1);
          continue;
        }
        break;  // a literal `[`
      }
      case '\\':
        if (p.size() > 1) p.remove_prefix(1);
        break;
      default:
        break;
    }
    if (t.empty() || t[0] != p[0]) return false;
    segment_start = p[0] == '/';
    p.remove_prefix(1);
    t.remove_prefix(1);
  }
  return t.empty();
}

}  // namespace

bool glob_match(std::string_view pattern, std::string_view text) {
  return match(pattern, text, true);
}

IgnoreRules::IgnoreRules(std::string_view text) {
  while (!text.empty()) {
    const size_t newline = text.find('\n');
    std::string line(text.substr(0, newline));
    text.remove_prefix(newline == std::string_view::npos ? text.size() : newline + 1);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    // Trailing spaces are dropped unless escaped with a backslash.
    while (!line.empty() && line.back() == ' ' &&
           !(line.size() >= 2 && line[line.size() - 2] == '\\')) {
      line.pop_back();
    }
    Rule rule;
    if (!line.empty() && line[0] == '!') {
      rule.negated = true;
      line.erase(0, 1);
    }
    if (!line.empty() && line.back() == '/' &&
        !(line.size() >= 2 && line[line.size() - 2] == '\\')) {
      rule.directory_only = true;
      line.pop_back();
    }
    if (line.empty()) continue;
    rule.anchored = line.find('/') != std::string::npos;
    if (line[0] == '/') line.erase(0, 1);
    if (line.empty()) continue;
    rule.pattern = std::move(line);
    rules_.push_back(std::move(rule));
  }
}

std::optional<bool> IgnoreRules::match(std::string_view relative, bool is_directory) const {
  const size_t slash = relative.rfind('/');
  const std::string_view name =
      slash == std::string_view::npos ? relative : relative.substr(slash + 1);
  for (auto rule = rules_.rbegin(); rule != rules_.rend(); ++rule) {
    if (rule->directory_only && !is_directory) continue;
    if (glob_match(rule->pattern, rule->anchored ? relative : name)) return !rule->negated;
  }
  return std::nullopt;
}

void IgnoreStack::push(std::string directory, IgnoreRules rules) {
  levels_.push_back(Level{std::move(directory), std::move(rules)});
}

void IgnoreStack::pop() {
  if (!levels_.empty()) levels_.pop_back();
}

bool IgnoreStack::ignored(std::string_view relative, bool is_directory) const {
  for (auto level = levels_.rbegin(); level != levels_.rend(); ++level) {
    std::string_view sub = relative;
    if (!level->directory.empty()) {
      if (sub.size() <= level->directory.size() ||
          sub.substr(0, level->directory.size()) != level->directory ||
          sub[level->directory.size()] != '/') {
        continue;
      }
      sub.remove_prefix(level->directory.size() + 1);
    }
    if (const std::optional<bool> verdict = level->rules.match(sub, is_directory)) {
      return *verdict;
    }
  }
  return false;
}

}  // namespace yagi::lsp
