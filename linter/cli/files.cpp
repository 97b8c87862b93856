#include "files.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "yagi/lint/glob.hpp"

namespace fs = std::filesystem;

namespace yagi::lint::cli {

namespace {

/// One line of a .gitignore file (gitignore(5)).
struct IgnorePattern {
  fs::path base;  // the directory of the .gitignore
  std::string glob;
  bool negate = false;
  bool directory_only = false;
  bool anchored = false;  // contains a `/`: relative to base, not any basename
};

std::vector<IgnorePattern> read_gitignore(const fs::path& directory) {
  std::vector<IgnorePattern> out;
  std::ifstream in(directory / ".gitignore");
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    // Trailing spaces are ignored unless escaped.
    while (!line.empty() && line.back() == ' ' &&
           (line.size() < 2 || line[line.size() - 2] != '\\')) {
      line.pop_back();
    }
    if (line.empty() || line[0] == '#') continue;
    IgnorePattern p;
    p.base = directory;
    if (line[0] == '!') {
      p.negate = true;
      line.erase(0, 1);
    } else if (line[0] == '\\') {
      line.erase(0, 1);
    }
    if (!line.empty() && line.back() == '/') {
      p.directory_only = true;
      line.pop_back();
    }
    p.anchored = line.find('/') != std::string::npos;
    if (!line.empty() && line[0] == '/') line.erase(0, 1);
    if (line.empty()) continue;
    p.glob = line;
    out.push_back(std::move(p));
  }
  return out;
}

bool ignored(const std::vector<IgnorePattern>& patterns, const fs::path& path, bool directory) {
  bool result = false;
  // The last matching pattern decides.
  for (const IgnorePattern& p : patterns) {
    if (p.directory_only && !directory) continue;
    const std::string rel = path.lexically_relative(p.base).generic_string();
    if (rel.empty() || rel.rfind("..", 0) == 0) continue;
    const bool match =
        p.anchored ? glob_match(p.glob, rel) : glob_match(p.glob, path.filename().string());
    if (match) result = !p.negate;
  }
  return result;
}

bool is_program(const fs::path& path) {
  const std::string ext = path.extension().string();
  return ext == ".y" || ext == ".yagi";
}

/// The .gitignore patterns of every directory from the repository's top (the nearest
/// ancestor holding `.git`) down to `directory`, excluded.
std::vector<IgnorePattern> ancestor_patterns(const fs::path& directory) {
  std::vector<fs::path> chain;
  std::error_code ec;
  for (fs::path d = directory.parent_path(); !d.empty(); d = d.parent_path()) {
    chain.push_back(d);
    if (fs::exists(d / ".git", ec) || d == d.parent_path()) break;
  }
  bool in_repository = false;
  for (const fs::path& d : chain) in_repository = in_repository || fs::exists(d / ".git", ec);
  std::vector<IgnorePattern> out;
  if (!in_repository) return out;
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
    auto more = read_gitignore(*it);
    out.insert(out.end(), more.begin(), more.end());
  }
  return out;
}

void walk(const fs::path& directory, std::vector<IgnorePattern> patterns, const Excluded& excluded,
          std::vector<std::string>& out) {
  auto own = read_gitignore(directory);
  patterns.insert(patterns.end(), own.begin(), own.end());
  std::vector<fs::directory_entry> entries;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(directory, ec)) entries.push_back(entry);
  std::sort(entries.begin(), entries.end());
  for (const auto& entry : entries) {
    const fs::path& path = entry.path();
    const bool is_dir = entry.is_directory(ec) && !entry.is_symlink(ec);
    if (is_dir && path.filename() == ".git") continue;
    if (ignored(patterns, path, is_dir) || excluded(path.string())) continue;
    if (is_dir) {
      walk(path, patterns, excluded, out);
    } else if (is_program(path) && entry.is_regular_file(ec)) {
      out.push_back(path.string());
    }
  }
}

}  // namespace

FileList collect_files(const std::vector<std::string>& paths, const Excluded& excluded,
                       bool force_exclude) {
  FileList list;
  for (const std::string& given : paths) {
    std::error_code ec;
    const fs::path path = fs::absolute(given, ec).lexically_normal();
    if (ec || !fs::exists(path, ec)) {
      list.errors.push_back(given + ": no such file or directory");
      continue;
    }
    if (fs::is_directory(path, ec)) {
      fs::path dir = path;
      if (dir.filename().empty()) dir = dir.parent_path();
      walk(dir, ancestor_patterns(dir), excluded, list.files);
    } else if (!force_exclude || !excluded(path.string())) {
      // A file named explicitly is linted whatever its extension or .gitignore say.
      list.files.push_back(path.string());
    }
  }
  std::sort(list.files.begin(), list.files.end());
  list.files.erase(std::unique(list.files.begin(), list.files.end()), list.files.end());
  return list;
}

}  // namespace yagi::lint::cli
