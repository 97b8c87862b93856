#include "yagi/lint/config.hpp"

#include <toml++/toml.h>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "yagi/lint/glob.hpp"
#include "yagi/diagnostics/codes.hpp"
#include "yagi/lint/registry.hpp"

namespace fs = std::filesystem;

namespace yagi::lint {

namespace {

[[noreturn]] void fail(const std::string& path, const toml::source_region& at,
                       const std::string& message) {
  throw ConfigError(path + ":" + std::to_string(at.begin.line) + ":" +
                    std::to_string(at.begin.column) + ": " + message);
}

std::string where(const std::string& path, const toml::source_region& at) {
  return path + ":" + std::to_string(at.begin.line) + ":" + std::to_string(at.begin.column);
}

/// Does `selector` (already validated) pick `code`?
bool selects(std::string_view selector, std::string_view code, std::string_view name) {
  if (selector == "ALL") return true;
  if (selector == code || selector == name) return true;
  return code.size() > selector.size() && code.substr(0, selector.size()) == selector;
}

bool any_selects(const std::vector<std::string>& selectors, std::string_view code) {
  std::string_view name;
  if (const Rule* rule = find_rule(code)) name = rule->info().name;
  for (const CodeInfo& info : all_codes()) {
    if (info.code == code) name = info.name;
  }
  for (const std::string& s : selectors) {
    if (selects(s, code, name)) return true;
  }
  return false;
}

std::vector<std::string> strings(const std::string& path, const toml::node& node,
                                 std::string_view key) {
  const toml::array* array = node.as_array();
  if (array == nullptr)
    fail(path, node.source(), std::string(key) + " must be an array of strings");
  std::vector<std::string> out;
  for (const toml::node& element : *array) {
    const auto* s = element.as_string();
    if (s == nullptr) fail(path, element.source(), std::string(key) + " must hold only strings");
    out.push_back(s->get());
  }
  return out;
}

std::vector<std::string> selectors(const std::string& path, const toml::node& node,
                                   std::string_view key) {
  std::vector<std::string> out = strings(path, node, key);
  const auto* array = node.as_array();
  for (size_t i = 0; i < out.size(); ++i) {
    resolve_selector(out[i], where(path, (*array)[i].source()));
  }
  return out;
}

void read_table(LintConfig& config, const toml::table& table, const std::string& path) {
  for (const auto& [key, node] : table) {
    const std::string k(key.str());
    if (k == "select") {
      config.select = selectors(path, node, k);
    } else if (k == "extend-select") {
      config.extend_select = selectors(path, node, k);
    } else if (k == "ignore") {
      config.ignore = selectors(path, node, k);
    } else if (k == "exclude") {
      config.exclude = strings(path, node, k);
    } else if (k == "severity") {
      const toml::table* levels = node.as_table();
      if (levels == nullptr) fail(path, node.source(), "severity must be a table");
      for (const auto& [rule, level_node] : *levels) {
        const std::string at = where(path, rule.source());
        const auto codes = resolve_selector(rule.str(), at);
        const auto* text = level_node.as_string();
        const auto level = text ? parse_level(text->get()) : std::nullopt;
        if (!level) {
          fail(path, level_node.source(),
               "the level of " + std::string(rule.str()) +
                   " must be \"error\", \"warning\", \"info\" or \"off\"");
        }
        for (const std::string& code : codes) config.levels[code] = *level;
      }
    } else if (k == "per-file-ignores") {
      const toml::table* files = node.as_table();
      if (files == nullptr) fail(path, node.source(), "per-file-ignores must be a table");
      for (const auto& [pattern, list] : *files) {
        PerFileIgnore entry{std::string(pattern.str()), {}};
        const std::vector<std::string> written =
            strings(path, list, "per-file-ignores." + entry.pattern);
        for (size_t i = 0; i < written.size(); ++i) {
          const auto codes =
              resolve_selector(written[i], where(path, (*list.as_array())[i].source()));
          entry.codes.insert(entry.codes.end(), codes.begin(), codes.end());
        }
        config.per_file_ignores.push_back(std::move(entry));
      }
    } else if (k == "options") {
      const toml::table* options = node.as_table();
      if (options == nullptr) fail(path, node.source(), "options must be a table");
      for (const auto& [option, value] : *options) {
        if (option.str() == "max-expansion") {
          const auto* n = value.as_integer();
          if (n == nullptr || n->get() < 1) {
            fail(path, value.source(), "max-expansion must be a positive integer");
          }
          config.options.max_expansion = static_cast<uint64_t>(n->get());
        } else {
          fail(path, option.source(),
               "unknown option " + std::string(option.str()) + " (known: max-expansion)");
        }
      }
    } else {
      fail(path, key.source(),
           "unknown key " + k +
               " (known: select, extend-select, ignore, exclude, severity, per-file-ignores, "
               "options)");
    }
  }
}

std::string relative_to(const std::string& base, const std::string& path) {
  if (base.empty()) return path;
  const fs::path rel = fs::weakly_canonical(fs::absolute(path)).lexically_relative(base);
  return rel.generic_string();
}

bool matches(const std::string& pattern, const std::string& base, const std::string& path) {
  const std::string rel = relative_to(base, path);
  if (glob_match(pattern, rel)) return true;
  // A pattern without `/` names a file (or directory) at any depth.
  if (pattern.find('/') == std::string::npos) {
    for (const auto& part : fs::path(rel)) {
      if (glob_match(pattern, part.string())) return true;
    }
  }
  // A directory pattern covers what is inside it, and `dir/**` names the directory too, so
  // a directory search can skip it whole.
  return glob_match(pattern + "/**", rel) || glob_match(pattern, rel + "/");
}

}  // namespace

std::vector<std::string> resolve_selector(std::string_view selector, const std::string& at) {
  std::vector<std::string> codes;
  for (const CodeInfo& info : all_codes()) {
    if (!selects(selector, info.code, info.name)) continue;
    if (info.severity == Severity::kError) {
      if (selector == "ALL" || selector.size() < info.code.size()) continue;  // groups skip them
      throw ConfigError(at + ": " + std::string(selector) +
                        " is an error of the core (yagi check); errors cannot be configured");
    }
    codes.emplace_back(info.code);
  }
  for (const Rule* rule : all_rules()) {
    if (selects(selector, rule->info().code, rule->info().name)) {
      codes.emplace_back(rule->info().code);
    }
  }
  if (codes.empty()) {
    throw ConfigError(at + ": unknown rule " + std::string(selector) +
                      " (a code such as L101, a name such as unused-action, a prefix such as "
                      "L1, or ALL)");
  }
  return codes;
}

Level LintConfig::level(std::string_view code, Level default_level) const {
  if (const auto it = levels.find(std::string(code)); it != levels.end()) return it->second;
  if (any_selects(ignore, code)) return Level::kOff;
  const bool chosen = (select && any_selects(*select, code)) || any_selects(extend_select, code);
  if (select && !chosen) return Level::kOff;
  // A rule that is off by default and chosen by name or group reports as a warning.
  if (chosen && default_level == Level::kOff) return Level::kWarning;
  return default_level;
}

bool LintConfig::ignored_in_file(std::string_view code, const std::string& file) const {
  for (const PerFileIgnore& entry : per_file_ignores) {
    bool listed = false;
    for (const std::string& c : entry.codes) listed = listed || c == code;
    if (listed && matches(entry.pattern, base_dir, file)) return true;
  }
  return false;
}

bool LintConfig::excluded(const std::string& file) const {
  for (const std::string& pattern : exclude) {
    if (matches(pattern, base_dir, file)) return true;
  }
  return false;
}

LintConfig parse_config(std::string_view text, const std::string& path, std::string_view table) {
  LintConfig config;
  config.path = path;
  if (!path.empty()) {
    config.base_dir = fs::weakly_canonical(fs::absolute(path)).parent_path().string();
  }
  toml::table document;
  try {
    document = toml::parse(text, path);
  } catch (const toml::parse_error& error) {
    fail(path, error.source(), std::string(error.description()));
  }
  if (table.empty()) {
    read_table(config, document, path);
    return config;
  }
  const toml::node* section = document.get(table);
  if (section == nullptr) return config;
  if (!section->is_table()) fail(path, section->source(), std::string(table) + " must be a table");
  read_table(config, *section->as_table(), path);
  return config;
}

LintConfig load_config(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path + ":1:1: cannot read the configuration file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const bool shared = fs::path(path).filename() == "yagi.toml";
  return parse_config(buffer.str(), path, shared ? "lint" : "");
}

std::optional<std::string> find_config(const std::string& directory) {
  std::error_code ec;
  fs::path dir = fs::weakly_canonical(fs::absolute(directory), ec);
  if (ec) return std::nullopt;
  while (true) {
    const fs::path own = dir / "yagi-lint.toml";
    if (fs::is_regular_file(own, ec)) return own.string();
    const fs::path shared = dir / "yagi.toml";
    if (fs::is_regular_file(shared, ec)) {
      // Only a yagi.toml that has a [lint] table configures the linter.
      std::ifstream in(shared);
      std::string line;
      while (std::getline(in, line)) {
        if (line.rfind("[lint]", 0) == 0 || line.rfind("[lint.", 0) == 0) return shared.string();
      }
    }
    if (!dir.has_parent_path() || dir.parent_path() == dir) return std::nullopt;
    dir = dir.parent_path();
  }
}

}  // namespace yagi::lint
