#pragma once

// The online driver (spec 8.4, 8.6): runs top-level items through the machine one
// transition at a time, committing each transition as it happens; after every online step
// it processes the queued exogenous events and writes the changed relations to the store.
// It is the machine's World: it counts steps and enforces --max-steps, --timeout and
// cancel, sends signals, traces, and plans `search` statements.

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "choosers.hpp"
#include "exec_error.hpp"
#include "machine.hpp"
#include "program_info.hpp"
#include "yagi/runtime/interpreter.hpp"

namespace yagi::runtime::engine {

class OnlineDriver final : public World {
 public:
  OnlineDriver(const frontend::Program& program, const sema::SemanticModel& model,
               SystemInterface& system, RunOptions options);

  Outcome run();
  /// Runs the top-level statements of items[0, end) only (runtime::initial_state()).
  Outcome run_prefix(size_t end);
  Outcome call(const std::string& name, const std::vector<Value>& arguments);
  /// Adopts a program that extends the current one (Interpreter::run_extension) and runs its
  /// top-level statements from `first_item` on.
  Outcome run_extension(const frontend::Program& program, const sema::SemanticModel& model,
                        size_t first_item);

  const State& state() const { return live_.state; }
  const Globals& globals() const { return live_.globals; }
  const ProgramInfo& info() const { return *info_; }
  uint64_t steps() const { return steps_; }
  uint64_t search_states() const { return search_states_; }
  uint64_t seed() const { return options_.seed; }

  // World
  uint64_t begin_step(const SourceRange& at) override;
  SignalResult execute(const SignalRequest& request) override;
  void trace(const TraceEntry& entry) override;
  std::ostream* output() override { return options_.output; }
  void begin_search(Config& config, const ast::Statement& search) override;
  void end_search(const SourceRange& at) override;

 private:
  /// Declares the store (again when the program gained relations) and starts the clock and the
  /// step budget: each run(), call() and run_extension() is bounded on its own, so a console
  /// session's inputs stay independent.
  void start();
  /// Runs the top-level statements of items[first, end); stops at the first that fails.
  Outcome run_items(size_t first, size_t end);
  /// Runs `first` (a top-level statement or a call) until its continuation is done.
  Outcome execute(Kont first);
  Outcome failed(const ExecError& error, const SourceRange& fallback);
  void check_stop(const SourceRange& at) const;
  void process_events(uint64_t step);
  void process_event(const ExogenousEvent& event);
  void commit();
  void warn(const std::string& message) const;

  const frontend::Program* program_;
  SystemInterface& system_;
  RunOptions options_;
  std::optional<ProgramInfo> info_;  // replaced by run_extension(); never empty
  FirstChooser first_;
  RandomChooser random_;
  OnlineChooser chooser_;
  std::unique_ptr<ReplayChooser> replay_;  // while a plan executes
  Config live_;
  ChangeLog log_;  // changes since the last commit to the store
  // Relations declared in the store; empty until the first declaration.
  std::optional<size_t> declared_relations_;
  std::chrono::steady_clock::time_point start_time_;
  uint64_t steps_ = 0;
  uint64_t steps_at_start_ = 0;  // steps_ when the current run() or call() began
  uint64_t search_states_ = 0;   // states expanded by the searches that found a plan
};

}  // namespace yagi::runtime::engine
