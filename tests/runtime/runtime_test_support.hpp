#pragma once

// Shared by the interpreter tests: load a program from text, a scripted fake robot, and a
// one-call "run this program" helper.

#include <doctest/doctest.h>

#include <deque>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "yagi/frontend/overlay_loader.hpp"
#include "yagi/frontend/program.hpp"
#include "yagi/runtime/interpreter.hpp"
#include "yagi/sema/model.hpp"

namespace yagi::test {

struct Loaded {
  std::unique_ptr<frontend::Program> program;
  sema::SemanticModel model;
  DiagnosticList diagnostics;  // program and checker diagnostics

  bool has_errors() const { return diagnostics.has_errors(); }
  std::string errors() const {
    std::string out;
    for (const Diagnostic& d : diagnostics.all()) out += d.code + ": " + d.message + "\n";
    return out;
  }
};

inline std::unique_ptr<Loaded> load_file(const std::string& path, frontend::SourceLoader& loader) {
  auto loaded = std::make_unique<Loaded>();
  loaded->program = std::make_unique<frontend::Program>(frontend::load_program(path, loader));
  loaded->diagnostics.append(loaded->program->diagnostics);
  loaded->model = sema::analyze(*loaded->program, loaded->diagnostics);
  return loaded;
}

/// Loads `text` as /virtual/t.y, whatever the checker says about it.
inline std::unique_ptr<Loaded> load_unchecked(const std::string& text) {
  frontend::FileSystemLoader files;
  frontend::OverlayLoader loader(files);
  loader.set("/virtual/t.y", text);
  return load_file("/virtual/t.y", loader);
}

/// Loads `text` as /virtual/t.y and requires it to be free of errors.
inline std::unique_ptr<Loaded> load_text(const std::string& text) {
  auto loaded = load_unchecked(text);
  INFO(loaded->errors());
  REQUIRE_FALSE(loaded->has_errors());
  return loaded;
}

/// A scripted robot: answers setting actions from a queue of lines (one per external
/// variable, like the console backend reading stdin), delivers events scheduled after a
/// step, and records every signal.
class FakeSystem : public runtime::SystemInterface {
 public:
  std::deque<std::string> answer_lines;
  std::vector<std::pair<uint64_t, runtime::ExogenousEvent>> scheduled;  // after step N
  std::vector<runtime::SignalRequest> requests;
  std::vector<uint64_t> polls;
  bool fail_signals = false;

  std::vector<std::string> signals() const {
    std::vector<std::string> out;
    for (const auto& r : requests) out.push_back(r.signal);
    return out;
  }

  runtime::SignalResult execute(const runtime::SignalRequest& request) override {
    requests.push_back(request);
    runtime::SignalResult result;
    if (fail_signals) {
      result.ok = false;
      result.error = "robot unplugged";
      return result;
    }
    for (const std::string& variable : request.externals) {
      if (answer_lines.empty()) break;  // a missing value: the interpreter must notice
      result.bindings[variable] = answer_lines.front();
      answer_lines.pop_front();
    }
    return result;
  }

  std::vector<runtime::ExogenousEvent> poll_events(uint64_t step) override {
    polls.push_back(step);
    std::vector<runtime::ExogenousEvent> due;
    for (auto it = scheduled.begin(); it != scheduled.end();) {
      if (it->first <= step) {
        due.push_back(it->second);
        it = scheduled.erase(it);
      } else {
        ++it;
      }
    }
    return due;
  }

  void schedule_by_name(uint64_t after_step, std::string name,
                        std::vector<std::pair<std::string, std::string>> values) {
    runtime::ExogenousEvent event;
    event.name = std::move(name);
    event.by_name = std::move(values);
    scheduled.emplace_back(after_step, std::move(event));
  }
  void schedule_by_position(uint64_t after_step, std::string name,
                            std::vector<std::string> values) {
    runtime::ExogenousEvent event;
    event.name = std::move(name);
    event.by_position = std::move(values);
    event.positional = true;
    scheduled.emplace_back(after_step, std::move(event));
  }
};

/// Everything one run produced.
struct RunResult {
  std::unique_ptr<Loaded> loaded;
  std::unique_ptr<FakeSystem> system = std::make_unique<FakeSystem>();
  std::unique_ptr<runtime::Interpreter> interpreter;
  runtime::Outcome outcome;
  std::ostringstream output;
  std::vector<std::string> warnings;
  std::vector<runtime::TraceEntry> trace;

  std::string state() const { return interpreter->format_state(); }
  std::string message() const { return outcome.failure ? outcome.failure->message : ""; }
};

/// Options for run_program; `choice` defaults to kFirst so results are deterministic.
inline runtime::RunOptions first_choice() {
  runtime::RunOptions options;
  options.choice = runtime::ChoiceMode::kFirst;
  return options;
}

/// Loads and runs `text`; `setup` may script the fake robot before the run. `checked`: the
/// program must pass the checker (the interpreter's contract); false runs it anyway, to test
/// the interpreter's own guards.
template <typename Setup>
std::unique_ptr<RunResult> run_program(const std::string& text, runtime::RunOptions options,
                                       Setup&& setup, bool checked = true) {
  auto result = std::make_unique<RunResult>();
  result->loaded = checked ? load_text(text) : load_unchecked(text);
  setup(*result->system);
  options.output = &result->output;
  RunResult* raw = result.get();
  if (!options.warning)
    options.warning = [raw](const std::string& w) { raw->warnings.push_back(w); };
  if (!options.trace) {
    options.trace = [raw](const runtime::TraceEntry& e) { raw->trace.push_back(e); };
  }
  result->interpreter = std::make_unique<runtime::Interpreter>(
      *result->loaded->program, result->loaded->model, *result->system, std::move(options));
  result->outcome = result->interpreter->run();
  return result;
}

inline std::unique_ptr<RunResult> run_program(const std::string& text,
                                              runtime::RunOptions options = first_choice()) {
  return run_program(text, std::move(options), [](FakeSystem&) {});
}

/// The line of `state` that prints `relation`.
inline std::string line_of(const std::string& state, const std::string& relation) {
  std::istringstream in(state);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(relation + " = ", 0) == 0) return line;
  }
  return "<no line for " + relation + ">";
}

}  // namespace yagi::test
