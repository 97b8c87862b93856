#pragma once

// Fluent assignments (spec 8.2) and effect blocks (spec 4: action effects and event bodies,
// which may assign, and use if, foreach and pick).
//
// Online, assignments change the state in place, tuple by tuple, and record each change in a
// ChangeLog; an effect that fails is rolled back from the log, which is what makes an action
// (and an event) all-or-nothing without copying the relations it touches. The log also tells
// the store which relations changed. While planning there is no log: each transition works
// on its own copy of the configuration, which a failure simply discards.

#include <ostream>

#include "choosers.hpp"
#include "frames.hpp"
#include "program_info.hpp"
#include "yagi/ast/ast.hpp"
#include "yagi/runtime/state.hpp"

namespace yagi::runtime::engine {

/// The tuple-level changes made to a state, in order, so they can be undone.
class ChangeLog {
 public:
  struct Change {
    RelationIndex relation = 0;
    Tuple tuple;
    bool inserted = false;  // else erased
  };

  void record(RelationIndex relation, const Tuple& tuple, bool inserted) {
    changes_.push_back(Change{relation, tuple, inserted});
  }
  size_t mark() const { return changes_.size(); }
  /// Undoes every change after `mark`, newest first, and forgets them.
  void undo_to(State& state, size_t mark);
  const std::vector<Change>& changes() const { return changes_; }
  void clear() { changes_.clear(); }

 private:
  std::vector<Change> changes_;
};

/// `F = S;`, `F += S;`, `F -= S;` (statement kind kFluentAssign) applied to `state`: S is
/// evaluated completely first, and every tuple added must have F's arity and lie in F's
/// column domains; all of that is checked before anything changes, so on a domain error it
/// throws with `state` unchanged. Changes are recorded in `log` when there is one.
void assign_relation(const ProgramInfo& info, const ast::Statement& statement, State& state,
                     Scope& scope, ChangeLog* log);

struct EffectContext {
  const ProgramInfo& info;
  State& state;
  Scope& scope;
  Chooser& chooser;
  ChangeLog* log = nullptr;        // online; the caller rolls back from it on failure
  std::ostream* output = nullptr;  // for `F;`; nullptr while planning
};

void run_effect(const ast::Block& block, EffectContext& context);

/// The program text of a range, for messages ("test is false: pos == {"c"}").
std::string source_text(const ProgramInfo& info, const SourceRange& range);

/// The matching tuples of a pick, ascending, or a failure when there is none.
std::vector<std::pair<Tuple, Bindings>> pick_candidates(const ProgramInfo& info,
                                                        const ast::Statement& pick,
                                                        const State& state, Scope& scope);

}  // namespace yagi::runtime::engine
