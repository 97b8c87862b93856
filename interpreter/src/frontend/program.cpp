#include "yagi/frontend/program.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>
#include <unordered_set>

#include "yagi/diagnostics/codes.hpp"
#include "yagi/syntax/lower.hpp"
#include "yagi/syntax/syntax_diagnostics.hpp"

namespace fs = std::filesystem;

namespace yagi::frontend {

std::string SourceLoader::resolve(const std::string& including_file, const std::string& relative) {
  const fs::path target(relative);
  if (target.is_absolute()) return target.lexically_normal().string();
  return (fs::path(including_file).parent_path() / target).lexically_normal().string();
}

std::optional<std::string> FileSystemLoader::read(const std::string& path, std::string& error) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec || !fs::exists(status)) {
    error = "no such file";
    return std::nullopt;
  }
  if (fs::is_directory(status)) {
    error = "is a directory, not a YAGI source file";
    return std::nullopt;
  }
  const auto size = fs::file_size(path, ec);
  if (!ec && size > max_bytes_) {
    error = "file is too large (" + std::to_string(size) + " bytes; the limit is " +
            std::to_string(max_bytes_) + ")";
    return std::nullopt;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = std::strerror(errno);
    return std::nullopt;
  }
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) {
    error = "read error";
    return std::nullopt;
  }
  return buffer.str();
}

namespace {

/// The identity of a file for "include each file once" and cycle detection.
std::string file_key(const std::string& path) {
  std::error_code ec;
  const fs::path canonical = fs::weakly_canonical(path, ec);
  if (!ec) return canonical.string();
  return fs::absolute(path, ec).lexically_normal().string();
}

class ProgramLoader {
 public:
  ProgramLoader(Program& program, SourceLoader& loader) : program_(program), loader_(loader) {}

  /// Loads a file and, depth first, everything it includes; appends its items to the
  /// program's execution order. Returns the file's id.
  FileId load(const std::string& path, std::string text) {
    const FileId id = program_.sources.add(path, std::move(text));
    const SourceFile& source = program_.sources.file(id);
    auto tree = std::make_unique<syntax::SyntaxTree>(syntax::SyntaxTree::parse(source.text));
    syntax::syntax_diagnostics(*tree, source, program_.diagnostics);
    program_.files.push_back(syntax::lower(*tree, id, ids_, program_.diagnostics));
    program_.trees.push_back(std::move(tree));

    const std::string key = file_key(path);
    loaded_.insert(key);
    stack_.push_back({key, path});
    // Index, not reference: the recursive loads below append to program_.files.
    const size_t count = program_.files[id].items.size();
    for (size_t i = 0; i < count; ++i) {
      ast::Item& item = program_.files[id].items[i];
      program_.items.push_back(&item);
      if (auto* include = std::get_if<ast::IncludeDirective>(&item.node)) {
        include->resolved = load_include(path, *include);
      }
    }
    stack_.pop_back();
    return id;
  }

 private:
  struct StackEntry {
    std::string key;
    std::string path;
  };

  FileId load_include(const std::string& including, const ast::IncludeDirective& include) {
    const std::string path = loader_.resolve(including, include.path);
    const std::string key = file_key(path);
    for (size_t i = 0; i < stack_.size(); ++i) {
      if (stack_[i].key != key) continue;
      std::string chain;
      for (size_t j = i; j < stack_.size(); ++j) chain += stack_[j].path + " → ";
      report(program_.diagnostics, Code::kIncludeCycle, include.range,
             "include cycle: " + chain + path);
      return kNoFile;
    }
    if (loaded_.count(key) != 0) return existing_id(key);  // each file once (spec 2)
    std::string error;
    std::optional<std::string> text = loader_.read(path, error);
    if (!text) {
      report(program_.diagnostics, Code::kIncludeNotFound, include.range,
             "cannot include \"" + include.path + "\" (" + path + "): " + error);
      return kNoFile;
    }
    return load(path, std::move(*text));
  }

  FileId existing_id(const std::string& key) const {
    for (FileId id = 0; id < program_.sources.size(); ++id) {
      if (file_key(program_.sources.file(id).path) == key) return id;
    }
    return kNoFile;
  }

  Program& program_;
  SourceLoader& loader_;
  syntax::NodeIdAllocator ids_;
  std::unordered_set<std::string> loaded_;
  std::vector<StackEntry> stack_;

 public:
  ast::NodeId node_count() const { return ids_.count(); }
};

}  // namespace

Program load_program(const std::string& path, SourceLoader& loader) {
  Program program;
  std::string error;
  std::optional<std::string> text = loader.read(path, error);
  if (!text) {
    program.load_error = "cannot read " + path + ": " + error;
    return program;
  }
  ProgramLoader builder(program, loader);
  builder.load(path, std::move(*text));
  program.node_count = builder.node_count();
  program.loaded = true;
  return program;
}

}  // namespace yagi::frontend
