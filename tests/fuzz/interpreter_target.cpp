// Fuzz target `interpreter`: source text -> check, then run online with small limits
// (200 steps, 500 search states, 1 s) against the sim backend with a script that answers
// every signal without bindings and reports one exogenous event after the second step, then
// call the first procedure of the program (if any) with "a" for each argument.
//
// A program with errors is not run, as `yagi run` does not run it. Most mutated inputs have
// some error, so the top-level items that contain an error (and any other place an error
// points to) are cut out of the text and the rest is checked again, for up to four rounds
// (cutting a declaration breaks its users); what then checks cleanly is run. With
// YAGI_FUZZ_STATS=1 the target prints at exit how many inputs it ran.
//
// Invariants: nothing throws out of the interpreter; a failure names a location in a file of
// the program; format_state() of the final state parses without syntax errors.

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "sim_backend.hpp"
#include "support.hpp"
#include "targets.hpp"
#include "yagi/frontend/program.hpp"
#include "yagi/runtime/interpreter.hpp"
#include "yagi/sema/model.hpp"
#include "yagi/syntax/syntax_tree.hpp"

namespace yagi::fuzz {
namespace {

runtime::backends::SimScript script() {
  // Events named after the samples' and fixtures' most common ones; unknown events are
  // reported as warnings and dropped, which is part of what is exercised.
  return runtime::backends::parse_sim_script(
      R"({"answers": [{"match": "^fail", "error": "scripted failure"}, {"match": ".*"}],
          "events": [{"after_step": 2, "name": "arrived", "args": ["alice"]},
                     {"on_signal": "go", "times": 3, "name": "stopped", "args": []}]})",
      "fuzz-sim.json");
}

void require_located(const frontend::Program& program, const runtime::Failure& failure) {
  if (!failure.range.valid()) return;
  require(failure.range.file < program.sources.size() &&
              failure.range.bytes.end <= program.sources.file(failure.range.file).text.size() &&
              failure.range.bytes.begin <= failure.range.bytes.end,
          "a run failure points outside the program: " + failure.message);
}

struct Checked {
  std::unique_ptr<frontend::Program> program;  // on the heap: the model points into it
  std::unique_ptr<sema::SemanticModel> model;
  DiagnosticList diagnostics;
};

Checked check(const std::string& text) {
  MemoryLoader loader;
  loader.set(kRootPath, text);
  Checked out;
  out.program = std::make_unique<frontend::Program>(frontend::load_program(kRootPath, loader));
  out.diagnostics = out.program->diagnostics;
  out.model = std::make_unique<sema::SemanticModel>(sema::analyze(*out.program, out.diagnostics));
  return out;
}

/// The text without the top-level items an error lies in, and without the ranges of errors
/// that lie in no item; nullopt when no error points into the text.
std::optional<std::string> cut_errors(const std::string& text, const Checked& checked) {
  std::vector<ByteRange> cuts;
  for (const Diagnostic& d : checked.diagnostics.all()) {
    if (d.severity != Severity::kError || !d.range.valid() || d.range.file != 0) continue;
    ByteRange cut = d.range.bytes;
    for (const ast::Item* item : checked.program->items) {
      const SourceRange range = std::visit([](const auto& node) { return node.range; }, item->node);
      if (range.file == 0 && range.bytes.begin <= cut.begin && cut.begin < range.bytes.end) {
        cut = range.bytes;
        break;
      }
    }
    cuts.push_back(cut);
  }
  if (cuts.empty()) return std::nullopt;
  std::sort(cuts.begin(), cuts.end(),
            [](const ByteRange& a, const ByteRange& b) { return a.begin < b.begin; });
  std::string out;
  uint32_t at = 0;
  for (const ByteRange& cut : cuts) {
    const uint32_t end = std::min<uint32_t>(cut.end, static_cast<uint32_t>(text.size()));
    if (cut.begin > at) out.append(text, at, cut.begin - at);
    at = std::max(at, end);
  }
  if (at < text.size()) out.append(text, at, std::string::npos);
  if (out == text) return std::nullopt;
  return out;
}

struct Counts {
  unsigned long inputs = 0;
  unsigned long run = 0;
  unsigned long run_after_cuts = 0;
  ~Counts() {
    if (std::getenv("YAGI_FUZZ_STATS") != nullptr) {
      std::fprintf(stderr, "interpreter target: %lu inputs, %lu run (%lu of them after cuts)\n",
                   inputs, run, run_after_cuts);
    }
  }
};

Counts counts;

}  // namespace

void run_interpreter(const uint8_t* data, size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  ++counts.inputs;
  Checked checked = check(text);
  int round = 0;
  while (checked.diagnostics.has_errors()) {
    if (++round > 4) return;
    auto rest = cut_errors(text, checked);
    if (!rest) return;
    text = std::move(*rest);
    checked = check(text);
  }
  ++counts.run;
  if (round > 0) ++counts.run_after_cuts;
  const frontend::Program& program = *checked.program;
  const sema::SemanticModel& model = *checked.model;

  runtime::backends::SimSystemInterface system(script());
  runtime::RunOptions options;
  options.seed = hash_of(text);
  options.choice = options.seed % 2 ? runtime::ChoiceMode::kRandom : runtime::ChoiceMode::kFirst;
  options.max_steps = 200;
  options.search_max_states = 500;
  options.timeout_seconds = 1;
  std::ostringstream output;
  options.output = &output;
  options.warning = [](const std::string&) {};
  runtime::Interpreter interpreter(program, model, system, options);
  const runtime::Outcome outcome = interpreter.run();
  require(outcome.ok == !outcome.failure.has_value(), "ok and failure disagree");
  if (outcome.failure) require_located(program, *outcome.failure);

  if (outcome.ok) {
    for (const ast::Item* item : program.items) {
      const auto* proc = std::get_if<ast::ProcDecl>(&item->node);
      if (proc == nullptr) continue;
      std::vector<runtime::Value> arguments(proc->parameters.size(), runtime::Value("a"));
      const runtime::Outcome called = interpreter.call(proc->name.text, arguments);
      if (called.failure) require_located(program, *called.failure);
      break;
    }
  }
  const std::string state = interpreter.format_state();
  require(!syntax::SyntaxTree::parse(state).has_errors(),
          "format_state() is not valid YAGI: " + excerpt(state));
}

}  // namespace yagi::fuzz
