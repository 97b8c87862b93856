#pragma once

// The interpreter (spec 8): online execution of a checked program against a system
// interface, with `search` as breadth-first offline planning. Embeddable: the `yagi run`
// command, the console, and the language server (hover-time evaluation, run from the
// editor) all use this API. Safe to cancel: set RunOptions::cancel from another thread.

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <ostream>
#include <random>
#include <string>
#include <vector>

#include "yagi/frontend/program.hpp"
#include "yagi/runtime/state.hpp"
#include "yagi/runtime/store.hpp"
#include "yagi/runtime/system_interface.hpp"
#include "yagi/sema/model.hpp"

namespace yagi::runtime {

enum class ChoiceMode {
  kRandom,  // pick/choose choose uniformly from a generator seeded with RunOptions::seed
  kFirst,   // deterministic: the first candidate in ascending tuple order / the first branch
};

/// One executed primitive action, as written to `--trace` (JSON lines).
struct TraceEntry {
  uint64_t step = 0;
  std::string action;
  std::vector<Value> arguments;
  std::optional<std::string> signal;            // absent for an action without `signal:`
  std::map<std::string, std::string> bindings;  // a setting action's external variables
};

/// Planning progress, reported periodically during a long search.
struct SearchProgress {
  uint64_t expanded = 0;  // states expanded so far
  uint64_t depth = 0;     // primitive actions in the plans now being explored
  double seconds = 0;
};

struct RunOptions {
  uint64_t seed = 0;
  ChoiceMode choice = ChoiceMode::kRandom;
  uint64_t max_steps = 0;                // online transition steps; 0 = unlimited
  uint64_t search_max_states = 1000000;  // states expanded by one search
  double timeout_seconds = 0;            // whole run; 0 = none
  std::ostream* output = nullptr;        // where `F;` prints; nullptr = nowhere
  SqliteStore* store = nullptr;          // store of record; nullptr = in memory only
  std::function<void(const TraceEntry&)> trace;
  std::function<void(const SearchProgress&)> progress;
  const std::atomic<bool>* cancel = nullptr;  // polled at every step and search expansion
  /// Problems that do not stop the run (an exogenous event that is unknown, has the wrong
  /// values, or whose body fails, is reported here and dropped); nullptr = std::cerr.
  std::function<void(const std::string&)> warning;
};

/// One level of the call stack at a failure.
struct StackFrame {
  std::string description;  // "proc inner()", "action never()"
  SourceRange call_site;    // where it was called
};

/// Why and where a run failed (spec 8.4: location and call stack).
struct Failure {
  std::string message;            // "precondition of never() is false"
  SourceRange range;              // the failing statement or expression
  std::vector<StackFrame> stack;  // innermost first
};

struct Outcome {
  bool ok = true;
  std::optional<Failure> failure;
};

class Interpreter {
 public:
  /// `program` and `model` must be free of errors (as `yagi check` reports them) and outlive
  /// the interpreter.
  Interpreter(const frontend::Program& program, const sema::SemanticModel& model,
              SystemInterface& system, RunOptions options);
  ~Interpreter();
  Interpreter(const Interpreter&) = delete;
  Interpreter& operator=(const Interpreter&) = delete;

  /// Runs the top-level items in order and stops at the first that fails.
  Outcome run();
  /// Calls a procedure (or an action) by name with argument values (used after run()).
  Outcome call(const std::string& name, const std::vector<Value>& arguments);
  /// Continues with a program that extends the current one, as a console session does with
  /// each input (spec 8.4: each input is independent): adopts `program` and `model` (checked
  /// like the first; they must outlive the interpreter, the previous ones need not) and runs
  /// only the top-level statements from `items[first_item]` on, stopping at the first that
  /// fails. The state, the global variables, the step count and the choice generator carry
  /// over; the limits apply to this call alone, like run() and call(). `program` must declare
  /// every relation of the current program at the same position in the same way (as it does
  /// when its text extends the current program's); the relations it adds start empty and are
  /// added to the store. Otherwise it throws std::invalid_argument, and the interpreter goes
  /// on with the current program as if the call had not been made.
  Outcome run_extension(const frontend::Program& program, const sema::SemanticModel& model,
                        size_t first_item);

  const State& state() const;
  /// The global variables (top-level `$x = v;`), names without `$`.
  const std::map<std::string, Value, std::less<>>& globals() const;
  /// Every relation, one line each, in declaration order, as a valid YAGI assignment with
  /// tuples sorted: `at = {<"Pk1", "Out">, <"Pk2", "Out">};` and `done = {};`.
  std::string format_state() const;
  /// Online transition steps executed so far.
  uint64_t steps() const;
  /// States expanded so far by the searches that found a plan (bench/interpreter_bench.cpp).
  uint64_t search_states() const;
  /// The seed in use (RunOptions::seed).
  uint64_t seed() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace yagi::runtime
