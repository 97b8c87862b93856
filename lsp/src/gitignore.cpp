#include "gitignore.hpp"

namespace yagi::lsp {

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
