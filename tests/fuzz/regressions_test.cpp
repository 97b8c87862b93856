// The fuzz targets without libFuzzer, in the normal build's CTest suite: every committed
// crash input (tests/fixtures/fuzz-regressions/TARGET/, one file per input found) and the
// seeds the fuzzing starts from, run through the same functions as the fuzz binaries.

#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "protocol/framing.hpp"
#include "protocol/jsonrpc.hpp"
#include "targets.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using yagi::format::test::slurp;
using Target = void (*)(const uint8_t*, size_t);

namespace {

void run(Target target, const std::string& input, const std::string& name) {
  INFO("input: " << name);
  CHECK_NOTHROW(target(reinterpret_cast<const uint8_t*>(input.data()), input.size()));
}

/// The crash inputs committed for `target`.
std::vector<fs::path> regressions(const std::string& target) {
  std::vector<fs::path> out;
  const fs::path dir = fs::path(YAGI_SOURCE_DIR) / "tests/fixtures/fuzz-regressions" / target;
  if (!fs::is_directory(dir)) return out;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.is_regular_file() && entry.path().filename() != "README.md") {
      out.push_back(entry.path());
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

void run_regressions(Target target, const std::string& name) {
  const std::vector<fs::path> inputs = regressions(name);
  for (const fs::path& input : inputs) run(target, slurp(input), input.filename().string());
  MESSAGE(inputs.size() << " regression inputs for " << name);
}

void run_yagi_seeds(Target target) {
  // Every YAGI file of the repository, as scripts/fuzz.sh collects the source seeds.
  const std::vector<fs::path> files = yagi::format::test::corpus();
  REQUIRE(files.size() > 20);
  for (const fs::path& file : files) run(target, slurp(file), file.string());
}

/// A protocol transcript (tests/fixtures/lsp/*.jsonl) as the client's byte stream: the raw
/// mode input of the jsonrpc target (a leading even byte, then the split byte).
std::string transcript_stream(const fs::path& transcript) {
  std::string stream("\0\x40", 2);
  std::istringstream lines(slurp(transcript));
  std::string line;
  const std::string dir = transcript.parent_path().string();
  while (std::getline(lines, line)) {
    if (line.empty() || line.starts_with("//")) continue;
    for (size_t at; (at = line.find("${FIXTURES}")) != std::string::npos;) {
      line.replace(at, 11, dir);
    }
    const auto entry = yagi::lsp::protocol::json::parse(line);
    if (entry.contains("send")) stream += yagi::lsp::protocol::frame(entry["send"].dump());
    if (entry.contains("send_raw")) stream += entry["send_raw"].get<std::string>();
  }
  return stream;
}

}  // namespace

TEST_CASE("fuzz source: regressions and seeds") {
  run_regressions(yagi::fuzz::run_source, "source");
  run_yagi_seeds(yagi::fuzz::run_source);
}

TEST_CASE("fuzz edits: regressions and seeds") {
  run_regressions(yagi::fuzz::run_edits, "edits");
  run_yagi_seeds(yagi::fuzz::run_edits);
}

TEST_CASE("fuzz interpreter: regressions and seeds") {
  run_regressions(yagi::fuzz::run_interpreter, "interpreter");
  run_yagi_seeds(yagi::fuzz::run_interpreter);
}

TEST_CASE("fuzz jsonrpc: regressions, transcripts and scripted sessions") {
  run_regressions(yagi::fuzz::run_jsonrpc, "jsonrpc");
  int transcripts = 0;
  for (const auto& entry :
       fs::directory_iterator(fs::path(YAGI_SOURCE_DIR) / "tests/fixtures/lsp")) {
    if (entry.path().extension() != ".jsonl") continue;
    run(yagi::fuzz::run_jsonrpc, transcript_stream(entry.path()), entry.path().string());
    ++transcripts;
  }
  CHECK(transcripts > 5);
  // Scripted sessions: an odd first byte, then bytes from a fixed generator.
  std::mt19937 rng(20261212);
  for (int session = 0; session < 40; ++session) {
    std::string input(1, '\x01');
    for (int i = 0; i < 200; ++i) input += static_cast<char>(rng() & 0xFF);
    run(yagi::fuzz::run_jsonrpc, input, "scripted session " + std::to_string(session));
  }
}
