#pragma once

// The transition system of spec 8.4-8.6 as a small-step machine, shared by online execution
// and search, so that a plan means exactly what online execution does.
//
// A configuration is (state, globals, activation stack, continuation). The continuation is a
// stack of work items (Kont), the top executed next: a run of statements still to execute, a
// foreach with its remaining iterations, "pop N binders", "return from a procedure", and the
// end of an executing plan. A `while` needs no item of its own: when its condition holds the
// machine pushes the `while` statement itself back, then the body. Every item runs in the
// innermost activation; a procedure call pushes an activation and a return item below its
// body, so the two stacks stay in step.
//
// advance() performs one transition. Each transition contains at most one online step (a
// primitive action, a test, an assignment, an if/while condition: spec 8.6) and makes its
// decisions through a Chooser; planning enumerates those decisions, online execution takes
// one. Online-only duties (counting steps, sending signals, tracing, printing, planning a
// nested `search`) go through World, which is null while planning.

#include <cstddef>
#include <memory>
#include <ostream>
#include <vector>

#include "choosers.hpp"
#include "effects.hpp"
#include "frames.hpp"
#include "program_info.hpp"
#include "yagi/runtime/interpreter.hpp"
#include "yagi/runtime/state.hpp"
#include "yagi/runtime/system_interface.hpp"

namespace yagi::runtime::engine {

/// The iterations a foreach still has: the bindings of each matching tuple, ascending,
/// computed once when the foreach starts (spec 8.4: S is evaluated once).
struct ForeachRun {
  std::vector<Bindings> iterations;
  size_t hash = 0;
};

/// A call made through Interpreter::call(): callee and argument values, no call statement.
struct Invocation {
  const ast::ActionDecl* action = nullptr;
  const ast::ProcDecl* procedure = nullptr;
  std::vector<Value> arguments;
  SourceRange site;
};

struct Kont {
  enum class Kind { kStatements, kForeach, kPopBinders, kReturn, kEndPlan, kInvoke };
  Kind kind = Kind::kStatements;
  const ast::Statement* next = nullptr;  // kStatements: [next, end); kForeach: the statement
  const ast::Statement* end = nullptr;
  std::shared_ptr<const ForeachRun> run;         // kForeach
  size_t count = 0;                              // kForeach: next iteration; kPopBinders: how many
  std::shared_ptr<const Invocation> invocation;  // kInvoke

  static Kont statements(const ast::Block& block);
  static Kont statement(const ast::Statement& statement);

  friend bool operator==(const Kont& a, const Kont& b);
  size_t hash() const;
};

struct Config {
  State state;
  Globals globals;
  std::vector<Activation> activations;  // never empty: [0] is the top level (or a search base)
  std::vector<Kont> kont;

  friend bool operator==(const Config& a, const Config& b) {
    return a.kont == b.kont && a.activations == b.activations && a.globals == b.globals &&
           a.state == b.state;
  }
  /// O(relations + bindings + continuation); relation hashes are cached in State.
  size_t hash() const;
};

/// The outside world of an online transition.
class World {
 public:
  virtual ~World() = default;
  /// An online step begins at `at`: enforces --max-steps, --timeout and cancel (throwing),
  /// and returns the step's number.
  virtual uint64_t begin_step(const SourceRange& at) = 0;
  virtual SignalResult execute(const SignalRequest& request) = 0;
  virtual void trace(const TraceEntry& entry) = 0;
  virtual std::ostream* output() = 0;
  /// A `search` statement is reached online: plan its body from `config` and, on success,
  /// push the body and a kEndPlan item so that the machine executes the plan (throws when
  /// no plan is found).
  virtual void begin_search(Config& config, const ast::Statement& search) = 0;
  /// The kEndPlan item is reached: the search block's plan has been executed.
  virtual void end_search(const SourceRange& at) = 0;
};

struct Transition {
  bool step = false;    // an online step (spec 8.6) happened
  bool action = false;  // a primitive action happened (the cost unit of search)
};

/// Performs the transition at the top of `config.kont` (which must not be empty). `world` is
/// null while planning. Relation changes are recorded in `log` when there is one (online);
/// a failing action's effect is then undone, so the state is as before the action. Throws
/// ExecError on failure; without a log `config` is then unusable (planning discards it).
Transition advance(const ProgramInfo& info, Config& config, Chooser& chooser, World* world,
                   ChangeLog* log);

/// Deeper procedure nesting fails rather than exhausting memory (a runaway recursion).
inline constexpr size_t kMaxCallDepth = 100000;

}  // namespace yagi::runtime::engine
