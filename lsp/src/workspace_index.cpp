#include "workspace_index.hpp"

#include <algorithm>
#include <deque>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "detect.hpp"
#include "gitignore.hpp"
#include "protocol/log.hpp"
#include "yagi/frontend/program.hpp"
#include "yagi/syntax/lower.hpp"

namespace yagi::lsp {
namespace fs = std::filesystem;

namespace {

// LSP SymbolKind values (as in documentSymbol).
constexpr int kFunction = 12;
constexpr int kVariable = 13;
constexpr int kConstant = 14;
constexpr int kEvent = 24;

std::optional<std::string> read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  return std::move(text).str();
}

bool has_yagi_extension(const fs::path& path) {
  const std::string ext = path.extension().string();
  return ext == ".y" || ext == ".yagi";
}

IgnoreRules rules_in(const fs::path& directory) {
  std::error_code ec;
  if (!fs::is_regular_file(directory / ".gitignore", ec)) return IgnoreRules{};
  const std::optional<std::string> text = read_file(directory / ".gitignore");
  return text ? IgnoreRules(*text) : IgnoreRules{};
}

std::string normal(const std::string& path) { return fs::path(path).lexically_normal().string(); }

}  // namespace

std::vector<IndexedSymbol> symbols_of(const ast::File& file, const SourceFile& source,
                                      Encoding encoding) {
  std::vector<IndexedSymbol> out;
  const auto add = [&](const ast::Name& name, std::string detail, int kind) {
    if (name.text.empty()) return;
    out.push_back(IndexedSymbol{name.text, std::move(detail), kind,
                                source.position(name.range.bytes.begin, encoding),
                                source.position(name.range.bytes.end, encoding)});
  };
  for (const ast::Item& item : file.items) {
    if (const auto* r = std::get_if<ast::RelationDecl>(&item.node)) {
      add(r->name, r->is_fact ? "fact" : "fluent", r->is_fact ? kConstant : kVariable);
    } else if (const auto* a = std::get_if<ast::ActionDecl>(&item.node)) {
      add(a->name, a->is_setting() ? "setting action" : "action", kFunction);
    } else if (const auto* p = std::get_if<ast::ProcDecl>(&item.node)) {
      add(p->name, "proc", kFunction);
    } else if (const auto* e = std::get_if<ast::EventDecl>(&item.node)) {
      add(e->name, "exogenous-event", kEvent);
    }
  }
  return out;
}

std::optional<IndexedFile> index_text(const std::string& path, const std::string& text,
                                      Encoding encoding) {
  if (!is_yagi_file(path, text)) return std::nullopt;
  SourceFile source{0, path, text, LineIndex(text)};
  const syntax::SyntaxTree tree = syntax::SyntaxTree::parse(text);
  syntax::NodeIdAllocator ids;
  DiagnosticList ignored;
  const ast::File file = syntax::lower(tree, 0, ids, ignored);
  IndexedFile out;
  out.path = path;
  out.symbols = symbols_of(file, source, encoding);
  frontend::FileSystemLoader loader;
  for (const ast::Item& item : file.items) {
    if (const auto* inc = std::get_if<ast::IncludeDirective>(&item.node)) {
      if (!inc->path.empty()) out.includes.push_back(loader.resolve(path, inc->path));
    }
  }
  return out;
}

WorkspaceIndex::~WorkspaceIndex() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

void WorkspaceIndex::start(std::vector<std::string> roots, Encoding encoding,
                           std::function<void(const ScanSummary&)> done) {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
  stop_ = false;
  encoding_ = encoding;
  roots_.clear();
  for (const std::string& root : roots) roots_.push_back(normal(root));
  {
    std::lock_guard<std::mutex> lock(mutex_);
    touched_.clear();
  }
  scanning_ = true;
  thread_ = std::thread([this, roots = roots_, done = std::move(done)]() mutable {
    run(std::move(roots), std::move(done));
  });
}

void WorkspaceIndex::wait() {
  if (thread_.joinable()) thread_.join();
}

/// One scan's walk: the caps and what it found.
struct WorkspaceIndex::Scan {
  WorkspaceIndex& index;
  ScanSummary summary;
  size_t files_read = 0;
  uintmax_t bytes_read = 0;
  std::set<std::string> seen;  // directories walked (canonical), against symlink loops

  bool stopped() const { return index.stop_ || summary.capped; }

  void cap(std::string why) {
    summary.capped = true;
    summary.cap = std::move(why);
  }

  void walk(const fs::path& directory, const std::string& relative, IgnoreStack& ignores,
            size_t depth) {
    std::error_code ec;
    const fs::path canonical = fs::canonical(directory, ec);
    if (ec || !seen.insert(canonical.string()).second) return;
    if (depth > index.limits_.max_depth) return;
    const IgnoreRules rules = rules_in(directory);
    const bool pushed = !rules.empty();
    if (pushed) ignores.push(relative, rules);
    std::vector<fs::directory_entry> entries;
    for (fs::directory_iterator it(directory, fs::directory_options::skip_permission_denied, ec),
         end;
         !ec && it != end; it.increment(ec)) {
      entries.push_back(*it);
    }
    std::sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) {
      return a.path().filename() < b.path().filename();
    });
    for (const fs::directory_entry& entry : entries) {
      if (stopped()) break;
      const std::string name = entry.path().filename().string();
      if (name == ".git") continue;
      const std::string child = relative.empty() ? name : relative + "/" + name;
      std::error_code status_ec;
      const bool is_directory = entry.is_directory(status_ec);  // follows symlinks
      if (ignores.ignored(child, is_directory)) continue;
      if (is_directory) {
        walk(entry.path(), child, ignores, depth + 1);
      } else if (entry.is_regular_file(status_ec) && has_yagi_extension(entry.path())) {
        consider(entry.path());
      }
    }
    if (pushed) ignores.pop();
  }

  void consider(const fs::path& path) {
    if (files_read >= index.limits_.max_files) {
      cap("more than " + std::to_string(index.limits_.max_files) + " files");
      return;
    }
    std::error_code ec;
    const uintmax_t size = fs::file_size(path, ec);
    if (ec || size > index.limits_.max_file_bytes) {
      ++summary.skipped;
      protocol::log_line("workspace index: skipped " + path.string() +
                         (ec ? " (unreadable)" : " (over the per-file limit)"));
      return;
    }
    if (bytes_read + size > index.limits_.max_total_bytes) {
      cap("more than " + std::to_string(index.limits_.max_total_bytes) + " bytes");
      return;
    }
    ++files_read;
    bytes_read += size;
    const std::optional<std::string> text = read_file(path);
    const std::string key = normal(path.string());
    std::optional<IndexedFile> indexed =
        text ? index_text(key, *text, index.encoding_) : std::nullopt;
    if (!indexed) {
      ++summary.skipped;
      return;
    }
    ++summary.files;
    std::lock_guard<std::mutex> lock(index.mutex_);
    if (index.touched_.count(key) == 0) index.files_[key] = std::move(*indexed);
  }
};

void WorkspaceIndex::run(std::vector<std::string> roots,
                         std::function<void(const ScanSummary&)> done) {
  Scan scan{*this, {}, 0, 0, {}};
  for (const std::string& root : roots) {
    if (scan.stopped()) break;
    IgnoreStack ignores;
    scan.walk(root, "", ignores, 0);
  }
  const bool stopped = stop_;
  scanning_ = false;
  if (stopped) return;
  if (scan.summary.capped) {
    protocol::log_line("workspace index: capped at " + scan.summary.cap + "; indexed " +
                       std::to_string(scan.summary.files) + " files");
  }
  if (done) done(scan.summary);
}

bool WorkspaceIndex::admitted(const std::string& path) const {
  const fs::path file(path);
  if (!has_yagi_extension(file)) return false;
  for (const std::string& root : roots_) {
    const fs::path relative = file.lexically_relative(root);
    if (relative.empty() || *relative.begin() == "..") continue;
    IgnoreStack ignores;
    fs::path directory(root);
    std::string so_far;
    bool ignored = false;
    size_t depth = 0;
    for (auto part = relative.begin(); part != relative.end() && !ignored; ++part) {
      const bool last = std::next(part) == relative.end();
      const std::string name = part->string();
      if (name == ".git" || ++depth > limits_.max_depth + 1) {
        ignored = true;
        break;
      }
      IgnoreRules rules = rules_in(directory);
      if (!rules.empty()) ignores.push(so_far, std::move(rules));
      so_far = so_far.empty() ? name : so_far + "/" + name;
      ignored = ignores.ignored(so_far, !last);
      directory /= *part;
    }
    if (!ignored) return true;
  }
  return false;
}

void WorkspaceIndex::update(const std::string& raw) {
  const std::string path = normal(raw);
  std::optional<IndexedFile> indexed;
  std::error_code ec;
  if (admitted(path) && fs::is_regular_file(path, ec) &&
      fs::file_size(path, ec) <= limits_.max_file_bytes && !ec) {
    if (const std::optional<std::string> text = read_file(path)) {
      indexed = index_text(path, *text, encoding_);
    }
  }
  std::lock_guard<std::mutex> lock(mutex_);
  if (scanning_) touched_.insert(path);
  if (indexed) {
    files_[path] = std::move(*indexed);
  } else {
    files_.erase(path);
  }
}

void WorkspaceIndex::remove(const std::string& raw) {
  const std::string path = normal(raw);
  std::lock_guard<std::mutex> lock(mutex_);
  if (scanning_) touched_.insert(path);
  files_.erase(path);
}

void WorkspaceIndex::visit(const std::function<void(const IndexedFile&)>& visit) const {
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& [path, file] : files_) visit(file);
}

size_t WorkspaceIndex::size() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return files_.size();
}

std::vector<std::string> WorkspaceIndex::includers(
    const std::string& path,
    const std::map<std::string, std::vector<std::string>>& overrides) const {
  std::map<std::string, std::vector<std::string>> included_by;  // reverse include edges
  const auto add = [&](const std::string& from, const std::vector<std::string>& includes) {
    for (const std::string& to : includes) included_by[to].push_back(from);
  };
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& [file, entry] : files_) {
      if (overrides.count(file) == 0) add(file, entry.includes);
    }
  }
  for (const auto& [file, includes] : overrides) add(file, includes);
  std::set<std::string> found;
  std::deque<std::string> queue{normal(path)};
  while (!queue.empty()) {
    const std::string next = std::move(queue.front());
    queue.pop_front();
    const auto it = included_by.find(next);
    if (it == included_by.end()) continue;
    for (const std::string& from : it->second) {
      if (found.insert(from).second) queue.push_back(from);
    }
  }
  found.erase(normal(path));
  return {found.begin(), found.end()};
}

}  // namespace yagi::lsp
