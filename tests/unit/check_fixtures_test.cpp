// Data-driven checks of `yagi check`'s diagnostics: the fixtures under tests/fixtures/check
// state their expected codes in comments (see the README there); every sample and every
// conformance program must check clean, except the conformance program that expects a
// static error.

#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "yagi/diagnostics/codes.hpp"
#include "yagi/frontend/program.hpp"
#include "yagi/sema/model.hpp"

namespace fs = std::filesystem;

namespace {

/// (file, 1-based line, code)
using Finding = std::tuple<std::string, uint32_t, std::string>;

std::string canonical(const std::string& path) { return fs::weakly_canonical(path).string(); }

std::vector<std::string> codes_in(const std::string& list) {
  std::vector<std::string> codes;
  static const std::regex code(R"([EW]\d{3})");
  for (auto it = std::sregex_iterator(list.begin(), list.end(), code); it != std::sregex_iterator();
       ++it) {
    codes.push_back(it->str());
  }
  return codes;
}

std::multiset<Finding> expectations(const yagi::SourceFile& file) {
  std::multiset<Finding> expected;
  static const std::regex expect(R"(//\s*expect(-next-line)?:\s*([EW0-9 ,]+))");
  std::istringstream in(file.text);
  uint32_t line = 0;
  for (std::string text; std::getline(in, text);) {
    ++line;
    std::smatch match;
    if (!std::regex_search(text, match, expect)) continue;
    const uint32_t target = match[1].matched ? line + 1 : line;
    for (const std::string& code : codes_in(match[2].str())) {
      expected.emplace(canonical(file.path), target, code);
    }
  }
  return expected;
}

struct Checked {
  yagi::frontend::Program program;
  yagi::DiagnosticList diagnostics;
};

Checked check(const fs::path& path) {
  yagi::frontend::FileSystemLoader loader;
  Checked result{yagi::frontend::load_program(path.string(), loader), {}};
  result.diagnostics = result.program.diagnostics;
  yagi::sema::analyze(result.program, result.diagnostics);
  return result;
}

std::multiset<Finding> findings(const Checked& checked) {
  std::multiset<Finding> actual;
  for (const yagi::Diagnostic& d : checked.diagnostics.all()) {
    const auto& file = checked.program.sources.file(d.range.file);
    actual.emplace(canonical(file.path), checked.program.sources.start_of(d.range).line, d.code);
  }
  return actual;
}

std::string describe(const std::multiset<Finding>& set) {
  std::string out;
  for (const auto& [file, line, code] : set) {
    out +=
        "  " + fs::path(file).filename().string() + ":" + std::to_string(line) + " " + code + "\n";
  }
  return out.empty() ? "  (none)\n" : out;
}

std::string messages(const Checked& checked) {
  std::string out;
  for (const yagi::Diagnostic& d : checked.diagnostics.all()) {
    const auto at = checked.program.sources.start_of(d.range);
    out += "  " + std::to_string(at.line) + ":" + std::to_string(at.column) + " " + d.code + " " +
           d.message + "\n";
  }
  return out;
}

std::vector<fs::path> programs_in(const fs::path& dir, bool recursive) {
  std::vector<fs::path> files;
  auto add = [&](const fs::directory_entry& entry) {
    if (entry.is_regular_file() && entry.path().extension() == ".y") files.push_back(entry.path());
  };
  if (recursive) {
    for (const auto& entry : fs::recursive_directory_iterator(dir)) add(entry);
  } else {
    for (const auto& entry : fs::directory_iterator(dir)) add(entry);
  }
  std::sort(files.begin(), files.end());
  return files;
}

const fs::path kSource(YAGI_SOURCE_DIR);

}  // namespace

TEST_CASE("every fixture produces exactly its expected diagnostics") {
  const auto fixtures = programs_in(kSource / "tests" / "fixtures" / "check", false);
  REQUIRE(fixtures.size() >= 10);
  std::set<std::string> covered;
  for (const auto& fixture : fixtures) {
    CAPTURE(fixture.filename().string());
    const Checked checked = check(fixture);
    REQUIRE(checked.program.loaded);
    std::multiset<Finding> expected;
    for (size_t id = 0; id < checked.program.sources.size(); ++id) {
      const auto more = expectations(checked.program.sources.file(static_cast<yagi::FileId>(id)));
      expected.insert(more.begin(), more.end());
    }
    for (const auto& finding : expected) covered.insert(std::get<2>(finding));
    const auto actual = findings(checked);
    INFO("expected:\n"
         << describe(expected) << "actual:\n"
         << describe(actual) << "messages:\n"
         << messages(checked));
    CHECK(actual == expected);
  }
  for (const yagi::CodeInfo& info : yagi::all_codes()) {
    CAPTURE(std::string(info.code));
    CHECK_MESSAGE(covered.count(std::string(info.code)) == 1, "no fixture expects this code");
  }
}

TEST_CASE("every sample checks clean") {
  const auto samples = programs_in(kSource / "samples", true);
  REQUIRE(samples.size() >= 6);
  for (const auto& sample : samples) {
    CAPTURE(sample.string());
    const Checked checked = check(sample);
    REQUIRE(checked.program.loaded);
    INFO("diagnostics:\n" << messages(checked));
    CHECK(checked.diagnostics.empty());
  }
}

TEST_CASE("conformance programs check clean unless they expect a static error") {
  const fs::path dir = kSource.parent_path() / "shared" / "conformance";
  if (!fs::exists(dir)) {
    MESSAGE("shared/conformance not found beside the checkout; skipped");
    return;
  }
  const auto programs = programs_in(dir, false);
  REQUIRE(programs.size() >= 10);
  for (const auto& program : programs) {
    CAPTURE(program.filename().string());
    fs::path exit_file = program;
    exit_file.replace_extension(".exit");
    int expected_exit = 0;
    if (fs::exists(exit_file)) std::ifstream(exit_file) >> expected_exit;
    const Checked checked = check(program);
    REQUIRE(checked.program.loaded);
    INFO("diagnostics:\n" << messages(checked));
    if (expected_exit == 2) {
      CHECK(checked.diagnostics.has_errors());
    } else {
      CHECK_FALSE(checked.diagnostics.has_errors());
    }
  }
}
