#pragma once

// A whole program: the root file and every file it includes (spec 2), parsed, lowered and
// spliced into one sequence of top-level items. File access goes through a SourceLoader so
// the language server can feed unsaved editor buffers.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "yagi/ast/ast.hpp"
#include "yagi/diagnostics/diagnostic.hpp"
#include "yagi/source/source.hpp"
#include "yagi/syntax/syntax_tree.hpp"

namespace yagi::frontend {

class SourceLoader {
 public:
  virtual ~SourceLoader() = default;
  /// The text of the file at `path` (as returned by resolve()), or nullopt with `error` set
  /// ("no such file", "is a directory", ...).
  virtual std::optional<std::string> read(const std::string& path, std::string& error) = 0;
  /// The path an `@include "relative"` in `including_file` names. The default resolves
  /// relative to the including file's directory and normalises the result lexically.
  virtual std::string resolve(const std::string& including_file, const std::string& relative);
};

/// Reads from the file system. Refuses directories and files over `max_bytes`.
class FileSystemLoader : public SourceLoader {
 public:
  explicit FileSystemLoader(size_t max_bytes = 64u << 20) : max_bytes_(max_bytes) {}
  std::optional<std::string> read(const std::string& path, std::string& error) override;

 private:
  size_t max_bytes_;
};

struct Program {
  SourceManager sources;
  /// One syntax tree per file, indexed by FileId.
  std::vector<std::unique_ptr<syntax::SyntaxTree>> trees;
  /// One lowered file per FileId.
  std::vector<ast::File> files;
  /// Every top-level item in execution order, includes spliced in place (each file once).
  std::vector<const ast::Item*> items;
  /// Syntax, include and lowering diagnostics of every file.
  DiagnosticList diagnostics;
  /// Number of NodeIds handed out (ids are 1..node_count).
  ast::NodeId node_count = 0;
  /// False when the root file itself could not be read; `load_error` says why.
  bool loaded = false;
  std::string load_error;
};

/// Loads `path` and everything it includes. Never throws for bad input: unreadable files,
/// syntax errors and include cycles become diagnostics.
Program load_program(const std::string& path, SourceLoader& loader);

}  // namespace yagi::frontend
