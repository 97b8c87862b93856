#pragma once

// The workspace index: every YAGI file under the workspace roots (`*.yagi`, and `*.y` files
// that are not Yacc/Bison, see detect.hpp), each parsed and lowered on its own (no includes
// followed, no checks) into its top-level declarations and its `@include`s. A background
// thread builds it after `initialized`, honouring `.gitignore` files (gitignore.hpp) and
// caps on the number and size of files; watched-file events and saves update it. It feeds
// workspace symbols and the cross-file search of references and rename (which programs
// include a file).

#include <atomic>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "yagi/ast/ast.hpp"
#include "yagi/source/source.hpp"

namespace yagi::lsp {

struct IndexLimits {
  size_t max_files = 5000;                // files read (YAGI or not)
  uintmax_t max_file_bytes = 1u << 20;    // larger files are skipped
  uintmax_t max_total_bytes = 50u << 20;  // the scan stops when reading more
  size_t max_depth = 64;                  // directory nesting
};

/// A top-level declaration.
struct IndexedSymbol {
  std::string name;
  std::string detail;  // "fluent", "fact", "action", "setting action", "proc", "exogenous-event"
  int kind = 0;        // LSP SymbolKind
  Position start;      // the declaring name, in the index's encoding
  Position end;
};

struct IndexedFile {
  std::string path;
  std::vector<IndexedSymbol> symbols;
  std::vector<std::string> includes;  // the paths its `@include`s name, resolved
};

/// The top-level declarations of one lowered file, positions in `encoding`.
std::vector<IndexedSymbol> symbols_of(const ast::File& file, const SourceFile& source,
                                      Encoding encoding);

/// Indexes one file's text on its own; nullopt when it is not a YAGI file.
std::optional<IndexedFile> index_text(const std::string& path, const std::string& text,
                                      Encoding encoding);

struct ScanSummary {
  size_t files = 0;     // YAGI files indexed
  size_t skipped = 0;   // files over the per-file limit, unreadable, or not YAGI
  bool capped = false;  // the scan stopped at a limit
  std::string cap;      // which limit, when capped
};

class WorkspaceIndex {
 public:
  explicit WorkspaceIndex(IndexLimits limits = {}) : limits_(limits) {}
  ~WorkspaceIndex();
  WorkspaceIndex(const WorkspaceIndex&) = delete;
  WorkspaceIndex& operator=(const WorkspaceIndex&) = delete;

  /// Scans `roots` (directories) on a background thread; `done` runs on that thread when
  /// the scan ends (not when it is stopped).
  void start(std::vector<std::string> roots, Encoding encoding,
             std::function<void(const ScanSummary&)> done);
  /// Blocks until the scan has ended.
  void wait();
  bool scanning() const { return scanning_; }

  /// Reads `path` from disk again (a watched file was created or changed, or was saved):
  /// indexed when it lies under a root, is not ignored, is a YAGI file and within the
  /// per-file limit; otherwise dropped from the index.
  void update(const std::string& path);
  void remove(const std::string& path);

  /// Calls `visit` for every indexed file (in path order), holding the index's lock.
  void visit(const std::function<void(const IndexedFile&)>& visit) const;
  size_t size() const;

  /// Every file whose program reads `path` through includes (directly or not), `path`
  /// itself excluded, in path order. `overrides` are the include lists of open buffers
  /// (by path), which win over the disk; open buffers outside the index count too.
  std::vector<std::string> includers(
      const std::string& path,
      const std::map<std::string, std::vector<std::string>>& overrides) const;

 private:
  struct Scan;
  void run(std::vector<std::string> roots, std::function<void(const ScanSummary&)> done);
  bool admitted(const std::string& path) const;

  IndexLimits limits_;
  Encoding encoding_ = Encoding::kUtf16;
  std::vector<std::string> roots_;
  mutable std::mutex mutex_;
  std::map<std::string, IndexedFile> files_;
  std::set<std::string> touched_;  // updated or removed while the scan ran: it keeps off them
  std::thread thread_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> scanning_{false};
};

}  // namespace yagi::lsp
