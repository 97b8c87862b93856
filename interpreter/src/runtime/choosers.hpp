#pragma once

// Who decides at a choice point (a `choose`, or a `pick` — in a procedure or inside an effect).
// Online: the first alternative or a seeded generator (spec 8.4); while planning: an
// enumerator that walks every alternative in the fixed order (spec 8.5); while executing a
// plan: the plan's recorded decisions. Actions are reported too, so that a plan records
// them and its execution can check it is still on the plan.

#include <cstddef>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "yagi/ast/ast.hpp"
#include "yagi/runtime/value.hpp"

namespace yagi::runtime::engine {

/// One decision of a plan, in execution order.
struct PlanStep {
  enum class Kind { kBranch, kTuple, kAction };
  Kind kind = Kind::kBranch;
  const void* at = nullptr;      // the choose/pick statement, or the action declaration
  size_t branch = 0;             // kBranch
  Tuple tuple;                   // kTuple: the chosen tuple (not its index: that survives events)
  std::vector<Value> arguments;  // kAction
};

class Chooser {
 public:
  virtual ~Chooser() = default;
  /// Index of the `choose` branch to run, < count (count >= 2).
  virtual size_t branch(const ast::Statement& at, size_t count) = 0;
  /// Index into `candidates` (the matching tuples, ascending, never empty) of the tuple a
  /// `pick` binds.
  virtual size_t tuple(const ast::Statement& at, const std::vector<Tuple>& candidates) = 0;
  /// A primitive action is about to execute.
  virtual void action(const ast::ActionDecl&, const std::vector<Value>&, const SourceRange&) {}
  /// Executing a plan: nested `search` statements are part of it, not planned again.
  virtual bool replaying() const { return false; }
};

class FirstChooser : public Chooser {
 public:
  size_t branch(const ast::Statement&, size_t) override { return 0; }
  size_t tuple(const ast::Statement&, const std::vector<Tuple>&) override { return 0; }
};

class RandomChooser : public Chooser {
 public:
  explicit RandomChooser(uint64_t seed) : generator_(seed) {}
  size_t branch(const ast::Statement&, size_t count) override { return uniform(count); }
  size_t tuple(const ast::Statement&, const std::vector<Tuple>& candidates) override {
    return uniform(candidates.size());
  }

 private:
  size_t uniform(size_t count) {
    return std::uniform_int_distribution<size_t>(0, count - 1)(generator_);
  }
  std::mt19937_64 generator_;
};

/// Enumerates every combination of decisions of one transition, in the fixed order: run the
/// transition once per combination; each run takes the decisions of `prefix` and then the
/// first alternative at every further choice point, and next() advances like an odometer
/// (the last choice point with alternatives left moves on, everything after it resets).
class EnumeratingChooser : public Chooser {
 public:
  explicit EnumeratingChooser(std::vector<size_t> prefix) : prefix_(std::move(prefix)) {}

  size_t branch(const ast::Statement& at, size_t count) override;
  size_t tuple(const ast::Statement& at, const std::vector<Tuple>& candidates) override;
  void action(const ast::ActionDecl& decl, const std::vector<Value>& arguments,
              const SourceRange&) override;

  /// The decisions this run took, for the plan.
  std::vector<PlanStep>& recorded() { return recorded_; }
  /// The prefix of the next run; false when every combination has been run.
  bool next(std::vector<size_t>& prefix) const;

 private:
  size_t decide(size_t count);

  std::vector<size_t> prefix_;
  std::vector<size_t> taken_;   // the index taken at each choice point of this run
  std::vector<size_t> counts_;  // the number of alternatives at each
  std::vector<PlanStep> recorded_;
};

/// Replays a plan: every decision must be the recorded one at the recorded statement, and
/// every action the recorded action with the recorded arguments; anything else means the
/// world changed under the plan ("execution deviated from the plan").
class ReplayChooser : public Chooser {
 public:
  explicit ReplayChooser(std::vector<PlanStep> plan) : plan_(std::move(plan)) {}

  size_t branch(const ast::Statement& at, size_t count) override;
  size_t tuple(const ast::Statement& at, const std::vector<Tuple>& candidates) override;
  void action(const ast::ActionDecl& decl, const std::vector<Value>& arguments,
              const SourceRange& at) override;
  bool replaying() const override { return true; }

 private:
  const PlanStep& expect(PlanStep::Kind kind, const void* at, const SourceRange& range);

  std::vector<PlanStep> plan_;
  size_t position_ = 0;
};

/// The online decision maker: the plan while one executes, otherwise the base mode.
class OnlineChooser : public Chooser {
 public:
  explicit OnlineChooser(Chooser& base) : base_(base) {}

  size_t branch(const ast::Statement& at, size_t count) override {
    return current().branch(at, count);
  }
  size_t tuple(const ast::Statement& at, const std::vector<Tuple>& candidates) override {
    return current().tuple(at, candidates);
  }
  void action(const ast::ActionDecl& decl, const std::vector<Value>& arguments,
              const SourceRange& at) override {
    current().action(decl, arguments, at);
  }
  bool replaying() const override { return replay_ != nullptr; }

  Chooser& base() { return base_; }
  void set_replay(ReplayChooser* replay) { replay_ = replay; }
  ReplayChooser* replay() { return replay_; }

 private:
  Chooser& current() { return replay_ != nullptr ? *replay_ : base_; }

  Chooser& base_;
  ReplayChooser* replay_ = nullptr;
};

/// The prefix every deviation message starts with.
inline constexpr const char* kDeviated = "execution deviated from the plan: ";

}  // namespace yagi::runtime::engine
