// Runs every conformance program (/work/shared/conformance, see its README.md) through the
// interpreter with `--choice first` semantics and a fake backend that honours the .stdin,
// .sim.json and .signals conventions, and compares the printed state (ignoring whitespace)
// and the exit status. A program whose .exit is 2 is a static error: the checker must reject
// it, and nothing runs.

#include <doctest/doctest.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "runtime_test_support.hpp"

namespace fs = std::filesystem;
using namespace yagi;

namespace {

fs::path conformance_dir() {
  if (const char* dir = std::getenv("YAGI_CONFORMANCE_DIR")) return dir;
  return fs::path(YAGI_SOURCE_DIR) / ".." / "shared" / "conformance";
}

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

std::string without_whitespace(std::string text) {
  text.erase(std::remove_if(text.begin(), text.end(),
                            [](unsigned char c) { return std::isspace(c) != 0; }),
             text.end());
  return text;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (!line.empty()) lines.push_back(line);
  }
  return lines;
}

/// The conformance fake: stdin lines answer external variables in order; a sim script
/// schedules events after steps and answers signals matching a regular expression.
class ConformanceSystem : public test::FakeSystem {
 public:
  struct Answer {
    std::regex match;
    std::map<std::string, std::string> bind;
  };
  std::vector<Answer> answers;

  runtime::SignalResult execute(const runtime::SignalRequest& request) override {
    if (!request.externals.empty()) {
      for (const Answer& answer : answers) {
        if (!std::regex_search(request.signal, answer.match)) continue;
        requests.push_back(request);
        runtime::SignalResult result;
        result.bindings = answer.bind;
        return result;
      }
    }
    return FakeSystem::execute(request);
  }

  void load_sim(const std::string& text) {
    const nlohmann::json json = nlohmann::json::parse(text);
    if (json.contains("answers")) {
      for (const nlohmann::json& a : json.at("answers")) {
        Answer answer;
        answer.match = std::regex(a.at("match").get<std::string>());
        if (a.contains("bind")) {
          for (const auto& item : a.at("bind").items()) {
            answer.bind[item.key()] = item.value().get<std::string>();
          }
        }
        answers.push_back(std::move(answer));
      }
    }
    if (!json.contains("events")) return;
    for (const nlohmann::json& e : json.at("events")) {
      runtime::ExogenousEvent event;
      event.name = e.at("name").get<std::string>();
      if (e.contains("args") && e.at("args").is_array()) {
        event.positional = true;
        for (const nlohmann::json& v : e.at("args"))
          event.by_position.push_back(v.get<std::string>());
      } else if (e.contains("args")) {
        for (const auto& item : e.at("args").items()) {
          event.by_name.emplace_back(item.key(), item.value().get<std::string>());
        }
      }
      scheduled.emplace_back(e.at("after_step").get<uint64_t>(), std::move(event));
    }
  }
};

void run_conformance(const fs::path& source) {
  const fs::path base = source.parent_path() / source.stem();
  const auto sibling = [&](const char* ext) { return fs::path(base.string() + ext); };
  int expected_exit = 0;
  if (fs::exists(sibling(".exit"))) expected_exit = std::stoi(slurp(sibling(".exit")));

  frontend::FileSystemLoader files;
  auto loaded = test::load_file(source.string(), files);
  if (expected_exit == 2) {
    CHECK(loaded->has_errors());  // a static error: rejected, nothing runs
    return;
  }
  INFO(loaded->errors());
  REQUIRE_FALSE(loaded->has_errors());

  ConformanceSystem system;
  if (fs::exists(sibling(".stdin"))) {
    for (const std::string& line : lines_of(slurp(sibling(".stdin")))) {
      system.answer_lines.push_back(line);
    }
  }
  if (fs::exists(sibling(".sim.json"))) system.load_sim(slurp(sibling(".sim.json")));

  runtime::RunOptions options;
  options.choice = runtime::ChoiceMode::kFirst;
  std::vector<std::string> warnings;
  options.warning = [&](const std::string& w) { warnings.push_back(w); };
  std::ostringstream output;
  options.output = &output;
  runtime::Interpreter interpreter(*loaded->program, loaded->model, system, options);
  const runtime::Outcome outcome = interpreter.run();

  INFO("failure: " << (outcome.failure ? outcome.failure->message : "none"));
  CHECK((outcome.ok ? 0 : 1) == expected_exit);
  const std::string state = interpreter.format_state();
  INFO("state:\n" << state);
  CHECK(without_whitespace(state) == without_whitespace(slurp(sibling(".expect"))));
  if (fs::exists(sibling(".signals"))) {
    CHECK(system.signals() == lines_of(slurp(sibling(".signals"))));
  }
  CHECK(warnings.empty());
}

}  // namespace

TEST_CASE("conformance programs") {
  const fs::path dir = conformance_dir();
  REQUIRE_MESSAGE(fs::is_directory(dir), "no conformance directory at " << dir);
  std::vector<fs::path> programs;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.is_regular_file() && entry.path().extension() == ".y")
      programs.push_back(entry.path());
  }
  std::sort(programs.begin(), programs.end());
  CHECK(programs.size() >= 16);
  for (const fs::path& program : programs) {
    SUBCASE(program.filename().string().c_str()) { run_conformance(program); }
  }
}
