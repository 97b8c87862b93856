#include "driver.hpp"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <tuple>

#include "files.hpp"
#include "yagi/frontend/overlay_loader.hpp"
#include "yagi/lint/fixes.hpp"

namespace fs = std::filesystem;

namespace yagi::lint::cli {

namespace {

constexpr int kOk = 0;
constexpr int kFindings = 1;
constexpr int kError = 2;

/// Configurations by directory: found upwards from each file's directory, loaded once.
class Configs {
 public:
  explicit Configs(const Options& options) : options_(options) {
    if (options.config) explicit_ = with_overrides(load_config(*options.config));
  }

  const LintConfig& for_file(const std::string& path) {
    if (explicit_) return *explicit_;
    const std::string dir = fs::path(path).parent_path().string();
    if (const auto it = by_directory_.find(dir); it != by_directory_.end()) return *it->second;
    const auto found = find_config(dir);
    const std::string key = found.value_or("");
    auto& config = by_file_[key];
    if (!config) {
      config =
          std::make_unique<LintConfig>(with_overrides(found ? load_config(*found) : LintConfig{}));
    }
    by_directory_[dir] = config.get();
    return *config;
  }

 private:
  LintConfig with_overrides(LintConfig config) const {
    for (const auto* list : {options_.select ? &*options_.select : nullptr, &options_.extend_select,
                             &options_.ignore}) {
      if (list == nullptr) continue;
      for (const std::string& s : *list) resolve_selector(s, "command line");
    }
    if (options_.select) config.select = options_.select;
    config.extend_select.insert(config.extend_select.end(), options_.extend_select.begin(),
                                options_.extend_select.end());
    config.ignore.insert(config.ignore.end(), options_.ignore.begin(), options_.ignore.end());
    return config;
  }

  const Options& options_;
  std::optional<LintConfig> explicit_;
  std::map<std::string, std::unique_ptr<LintConfig>> by_file_;
  std::map<std::string, const LintConfig*> by_directory_;
};

struct Linted {
  std::string root;
  std::unique_ptr<LintedProgram> linted;
};

/// Lints every file; files that another linted file includes are linted as part of that
/// program only (they are not programs of their own in this run).
std::vector<Linted> lint_all(const std::vector<std::string>& files, Configs& configs,
                             frontend::SourceLoader& loader, bool& failed) {
  std::vector<Linted> programs;
  for (const std::string& file : files) {
    auto linted = std::make_unique<LintedProgram>(lint_file(file, loader, configs.for_file(file)));
    if (!linted->program.loaded) {
      std::cerr << "yagi-lint: " << linted->program.load_error << "\n";
      failed = true;
      continue;
    }
    programs.push_back({linted->program.sources.file(0).path, std::move(linted)});
  }
  std::set<std::string> included;
  for (const Linted& p : programs) {
    for (FileId id = 1; id < p.linted->program.sources.size(); ++id) {
      included.insert(p.linted->program.sources.file(id).path);
    }
  }
  std::vector<Linted> roots;
  for (Linted& p : programs) {
    if (included.count(p.root) == 0) roots.push_back(std::move(p));
  }
  return roots;
}

/// Findings of every program, each once. A program-scoped finding (unused, never written,
/// ...) in a file that several programs share is kept only if every program that loaded the
/// file reports it: a declaration one program uses is used.
std::vector<Record> merge(const std::vector<Linted>& programs) {
  using Key = std::tuple<std::string, uint32_t, uint32_t, std::string, std::string>;
  std::map<std::string, size_t> loaded_by;
  std::map<Key, std::pair<Record, size_t>> found;
  std::vector<Key> order;
  for (const Linted& p : programs) {
    const frontend::Program& program = p.linted->program;
    for (FileId id = 0; id < program.sources.size(); ++id)
      ++loaded_by[program.sources.file(id).path];
    std::set<Key> seen_here;
    for (const Finding& f : p.linted->result.findings) {
      Record r = to_record(program, f);
      Key key{r.path, r.start.line, r.start.column, r.code, r.message};
      if (!seen_here.insert(key).second) continue;
      auto [it, inserted] = found.try_emplace(key, std::move(r), 0);
      ++it->second.second;
      if (inserted) order.push_back(key);
    }
  }
  std::vector<Record> records;
  for (const Key& key : order) {
    auto& [record, count] = found.at(key);
    if (record.program_scoped && count < loaded_by[record.path]) continue;
    records.push_back(std::move(record));
  }
  std::stable_sort(records.begin(), records.end(), [](const Record& a, const Record& b) {
    return std::tie(a.display, a.start.line, a.start.column, a.code) <
           std::tie(b.display, b.start.line, b.start.column, b.code);
  });
  return records;
}

int fix_files(const Options& options, const std::vector<std::string>& roots, Configs& configs,
              bool& failed) {
  frontend::FileSystemLoader disk;
  frontend::OverlayLoader overlay(disk);
  std::map<std::string, std::string> original;
  std::map<std::string, std::string> fixed;
  size_t applied = 0;
  for (const std::string& root : roots) {
    FixResult result = fix_program(root, overlay, configs.for_file(root), options.unsafe_fixes);
    if (!result.stopped.empty()) {
      std::cerr << "yagi-lint: " << display_path(root) << ": " << result.stopped << "\n";
    }
    for (const auto& [path, text] : result.original) original.emplace(path, text);
    for (const auto& [path, text] : result.fixed) {
      fixed[path] = text;
      overlay.set(path, text);  // programs that share the file see the fixed text
    }
    applied += result.applied;
  }
  if (options.diff) {
    bool any = false;
    for (const auto& [path, text] : fixed) {
      const std::string diff = unified_diff(display_path(path), original[path], text);
      any = any || !diff.empty();
      std::cout << diff;
    }
    std::cerr << "yagi-lint: " << applied << (applied == 1 ? " fix" : " fixes") << " in "
              << fixed.size() << (fixed.size() == 1 ? " file" : " files") << " (not written)\n";
    return any && !options.exit_zero ? kFindings : kOk;
  }
  for (const auto& [path, text] : fixed) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out) {
      std::cerr << "yagi-lint: cannot write " << path << "\n";
      failed = true;
    }
  }
  std::cerr << "yagi-lint: fixed " << applied << (applied == 1 ? " finding" : " findings") << " in "
            << fixed.size() << (fixed.size() == 1 ? " file" : " files") << "\n";
  return kOk;
}

Level level_of(Severity severity) {
  if (severity == Severity::kError) return Level::kError;
  if (severity == Severity::kWarning) return Level::kWarning;
  return Level::kInfo;
}

}  // namespace

int run(const Options& options) {
  try {
    Configs configs(options);
    bool failed = false;
    const FileList list = collect_files(
        options.paths,
        [&](const std::string& path) { return configs.for_file(path).excluded(path); },
        options.force_exclude);
    for (const std::string& error : list.errors) std::cerr << "yagi-lint: " << error << "\n";
    failed = !list.errors.empty();

    frontend::FileSystemLoader loader;
    std::vector<Linted> programs = lint_all(list.files, configs, loader, failed);
    if (options.fix || options.diff) {
      std::vector<std::string> roots;
      for (const Linted& p : programs) roots.push_back(p.root);
      const int status = fix_files(options, roots, configs, failed);
      if (options.diff) return failed ? kError : status;
      programs = lint_all(list.files, configs, loader, failed);  // what is left
    }

    const std::vector<Record> records = merge(programs);
    if (options.statistics) {
      write_statistics(std::cout, records);
    } else if (options.format == "json") {
      write_json(std::cout, records);
    } else if (options.format == "sarif") {
      write_sarif(std::cout, records);
    } else if (options.format == "github") {
      write_github(std::cout, records);
    } else {
      write_text(std::cout, records);
    }
    if (failed) return kError;
    if (options.exit_zero) return kOk;
    for (const Record& r : records) {
      if (level_of(r.severity) >= options.fail_on) return kFindings;
    }
    return kOk;
  } catch (const ConfigError& error) {
    std::cerr << "yagi-lint: " << error.what() << "\n";
    return kError;
  }
}

}  // namespace yagi::lint::cli
