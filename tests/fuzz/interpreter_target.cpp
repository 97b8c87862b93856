// Fuzz target `interpreter`: source text -> check, then run online with small limits
// (200 steps, 500 search states, 1 s) against the sim backend with a script that answers
// every signal without bindings and reports one exogenous event after the second step, then
// call the first procedure of the program (if any) with "a" for each argument. Programs with errors
// are not run, as `yagi run` does not run them.
//
// Invariants: nothing throws out of the interpreter; a failure names a location in a file of
// the program; format_state() of the final state parses without syntax errors.

#include <sstream>
#include <string>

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

}  // namespace

void run_interpreter(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  MemoryLoader loader;
  loader.set(kRootPath, text);
  const frontend::Program program = frontend::load_program(kRootPath, loader);
  DiagnosticList diagnostics = program.diagnostics;
  const sema::SemanticModel model = sema::analyze(program, diagnostics);
  if (diagnostics.has_errors()) return;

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
