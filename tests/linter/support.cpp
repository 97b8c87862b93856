#include "support.hpp"

#include <fstream>
#include <random>
#include <regex>
#include <sstream>

namespace yagi::lint::test {

LintedProgram lint_path(const fs::path& path, const LintConfig& config) {
  frontend::FileSystemLoader loader;
  return lint_file(path.string(), loader, config);
}

LintedProgram lint_text(const std::string& text, const LintConfig& config,
                        const std::string& name) {
  frontend::FileSystemLoader disk;
  frontend::OverlayLoader overlay(disk);
  const std::string path = (fs::temp_directory_path() / "yagi-lint-test" / name).string();
  overlay.set(path, text);
  return lint_file(path, overlay, config);
}

std::multiset<Expected> expectations(const frontend::Program& program) {
  std::multiset<Expected> expected;
  static const std::regex expect(R"(//\s*expect(-next-line)?:\s*([ELW0-9 ,]+))");
  static const std::regex code(R"([ELW]\d{3})");
  for (FileId id = 0; id < program.sources.size(); ++id) {
    const SourceFile& file = program.sources.file(id);
    std::istringstream in(file.text);
    uint32_t line = 0;
    for (std::string text; std::getline(in, text);) {
      ++line;
      std::smatch match;
      if (!std::regex_search(text, match, expect)) continue;
      const uint32_t target = match[1].matched ? line + 1 : line;
      const std::string list = match[2].str();
      for (auto it = std::sregex_iterator(list.begin(), list.end(), code);
           it != std::sregex_iterator(); ++it) {
        expected.emplace(fs::path(file.path).filename().string(), target, it->str());
      }
    }
  }
  return expected;
}

std::multiset<Expected> findings(const LintedProgram& linted) {
  std::multiset<Expected> actual;
  for (const Finding& f : linted.result.findings) {
    const SourceFile& file = linted.program.sources.file(f.diagnostic.range.file);
    actual.emplace(fs::path(file.path).filename().string(),
                   linted.program.sources.start_of(f.diagnostic.range).line, f.diagnostic.code);
  }
  return actual;
}

std::string describe(const std::multiset<Expected>& set) {
  std::string out;
  for (const auto& [file, line, code] : set) {
    out += "  " + file + ":" + std::to_string(line) + " " + code + "\n";
  }
  return out.empty() ? "  (none)\n" : out;
}

std::string messages(const LintedProgram& linted) {
  std::string out;
  for (const Finding& f : linted.result.findings) {
    const auto at = linted.program.sources.start_of(f.diagnostic.range);
    out += "  " + std::to_string(at.line) + ":" + std::to_string(at.column) + " " +
           f.diagnostic.code + " " + f.diagnostic.message + "\n";
  }
  return out;
}

std::vector<std::string> codes(const LintResult& result) {
  std::vector<std::string> out;
  for (const Finding& f : result.findings) out.push_back(f.diagnostic.code);
  return out;
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

fs::path scratch_directory(const std::string& name) {
  std::random_device random;
  const fs::path dir =
      fs::temp_directory_path() / ("yagi-lint-" + name + "-" + std::to_string(random()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

}  // namespace yagi::lint::test
