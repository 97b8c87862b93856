// Includes (spec 2): relative to the including file, nested, each file once, cycles
// reported; and unsaved buffers served through the loader interface.

#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>

#include "yagi/frontend/overlay_loader.hpp"
#include "yagi/frontend/program.hpp"

namespace fs = std::filesystem;
using yagi::frontend::FileSystemLoader;
using yagi::frontend::load_program;
using yagi::frontend::OverlayLoader;

namespace {

/// A SourceLoader over an in-memory map: no file system involved.
class MapLoader : public yagi::frontend::SourceLoader {
 public:
  std::map<std::string, std::string> files;
  std::vector<std::string> reads;
  std::optional<std::string> read(const std::string& path, std::string& error) override {
    reads.push_back(path);
    const auto it = files.find(path);
    if (it == files.end()) {
      error = "no such file";
      return std::nullopt;
    }
    return it->second;
  }
};

size_t count_code(const yagi::frontend::Program& p, const std::string& code) {
  size_t n = 0;
  for (const auto& d : p.diagnostics.all()) n += d.code == code ? 1 : 0;
  return n;
}

}  // namespace

TEST_CASE("includes resolve relative to the including file, nest, and splice in order") {
  MapLoader loader;
  loader.files["/p/main.y"] = "@include \"lib/a.y\";\nfluent m[String];\n";
  loader.files["/p/lib/a.y"] = "fluent a[String];\n@include \"../shared/b.y\";\n";
  loader.files["/p/shared/b.y"] = "fluent b[String];\n";
  const auto program = load_program("/p/main.y", loader);
  REQUIRE(program.loaded);
  CHECK(program.diagnostics.empty());
  REQUIRE(program.sources.size() == 3);
  CHECK(program.sources.file(1).path == "/p/lib/a.y");
  CHECK(program.sources.file(2).path == "/p/shared/b.y");
  // Execution order: include(a), a's fluent, include(b), b's fluent, m's fluent.
  std::vector<std::string> names;
  for (const auto* item : program.items) {
    if (const auto* r = std::get_if<yagi::ast::RelationDecl>(&item->node)) {
      names.push_back(r->name.text);
    }
  }
  CHECK(names == std::vector<std::string>{"a", "b", "m"});
  const auto* include = std::get_if<yagi::ast::IncludeDirective>(&program.items.front()->node);
  REQUIRE(include != nullptr);
  CHECK(include->resolved == 1);
}

TEST_CASE("a file included twice is loaded once; the second include is a no-op") {
  MapLoader loader;
  loader.files["/p/main.y"] = "@include \"d.y\";\n@include \"./d.y\";\n";
  loader.files["/p/d.y"] = "fluent d[String];\n";
  const auto program = load_program("/p/main.y", loader);
  CHECK(program.diagnostics.empty());
  CHECK(program.sources.size() == 2);
  CHECK(loader.reads.size() == 2);
  const auto* second = std::get_if<yagi::ast::IncludeDirective>(&program.items.back()->node);
  REQUIRE(second != nullptr);
  CHECK(second->resolved == 1);
}

TEST_CASE("include cycles and missing files are diagnostics, not failures") {
  MapLoader loader;
  loader.files["/p/a.y"] = "@include \"b.y\";\n@include \"gone.y\";\n";
  loader.files["/p/b.y"] = "@include \"a.y\";\n";
  const auto program = load_program("/p/a.y", loader);
  REQUIRE(program.loaded);
  CHECK(count_code(program, "E011") == 1);
  CHECK(count_code(program, "E010") == 1);
  for (const auto& d : program.diagnostics.all()) {
    if (d.code == "E011") CHECK(d.message.find("/p/a.y → /p/b.y → /p/a.y") != std::string::npos);
  }
}

TEST_CASE("a self-include is a cycle") {
  MapLoader loader;
  loader.files["/p/a.y"] = "@include \"a.y\";\n";
  const auto program = load_program("/p/a.y", loader);
  CHECK(count_code(program, "E011") == 1);
}

TEST_CASE("an unreadable root file is reported without a diagnostic position") {
  MapLoader loader;
  const auto program = load_program("/p/none.y", loader);
  CHECK_FALSE(program.loaded);
  CHECK(program.load_error == "cannot read /p/none.y: no such file");
}

TEST_CASE("unsaved buffers shadow the file system, includes included") {
  const fs::path dir = fs::temp_directory_path() / "yagi-overlay-test";
  fs::create_directories(dir);
  std::ofstream(dir / "main.y") << "@include \"lib.y\";\n";
  std::ofstream(dir / "lib.y") << "fluent on_disk[String];\n";
  FileSystemLoader disk;
  OverlayLoader overlay(disk);
  overlay.set((dir / "lib.y").string(), "fluent in_buffer[String];\n");
  const auto program = load_program((dir / "main.y").string(), overlay);
  REQUIRE(program.loaded);
  const auto* decl = std::get_if<yagi::ast::RelationDecl>(&program.items.back()->node);
  REQUIRE(decl != nullptr);
  CHECK(decl->name.text == "in_buffer");
  overlay.remove((dir / "lib.y").string());
  const auto again = load_program((dir / "main.y").string(), overlay);
  const auto* disk_decl = std::get_if<yagi::ast::RelationDecl>(&again.items.back()->node);
  REQUIRE(disk_decl != nullptr);
  CHECK(disk_decl->name.text == "on_disk");
  fs::remove_all(dir);
}

TEST_CASE("the file system loader refuses directories and oversized files") {
  const fs::path dir = fs::temp_directory_path() / "yagi-loader-test";
  fs::create_directories(dir);
  std::ofstream(dir / "big.y") << std::string(2048, ' ');
  FileSystemLoader small(1024);
  std::string error;
  CHECK_FALSE(small.read(dir.string(), error));
  CHECK(error.find("directory") != std::string::npos);
  CHECK_FALSE(small.read((dir / "big.y").string(), error));
  CHECK(error.find("too large") != std::string::npos);
  fs::remove_all(dir);
}
