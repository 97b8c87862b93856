#pragma once

// The state a document's features show (hover values, yagi.state, yagi.evaluate): the final
// state of the last run started from the editor for that document, when there is one, else
// the initial state — the relations after the top-level initialisation (runtime/inspect.hpp).
// The initial state is computed once per program (workspace generation) and never for a
// program with errors.

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "analysis.hpp"
#include "yagi/runtime/inspect.hpp"

namespace yagi::lsp {

/// The final state of a run, kept by relation name (the program may change afterwards).
struct LastRun {
  int run_id = 0;
  std::string uri;
  bool ok = false;
  bool cancelled = false;
  uint64_t steps = 0;
  std::map<std::string, runtime::TupleSet> relations;
  runtime::GlobalValues globals;
};

/// A state of the analysed program, ready to inspect.
struct StateView {
  enum class Kind { kInitial, kLastRun };
  Kind kind = Kind::kInitial;
  runtime::Snapshot snapshot;
  /// One sentence saying which state this is, for hovers: "Initial state (after the
  /// top-level initialisation; ...)." / "Final state of run 2 (completed, 14 steps).".
  std::string description;
  std::shared_ptr<const runtime::Inspector> inspector;  // for the analysis' program

  const char* kind_name() const { return kind == Kind::kInitial ? "initial" : "lastRun"; }
};

/// What a feature gets: a view, or why there is none.
struct StateLookup {
  std::shared_ptr<const StateView> view;
  std::string unavailable;  // when view is null: "the program has errors"
};

/// True when the loader or the checker reported an error (lint findings do not count).
bool has_program_errors(const Analysis& analysis);

class ProgramStates {
 public:
  /// The state to show for `analysis` (the current analysis of document `uri`, computed at
  /// workspace `generation`), with `last` the document's last run, if any.
  StateLookup state(const std::string& uri, const Analysis& analysis, uint64_t generation,
                    const std::shared_ptr<const LastRun>& last);

 private:
  struct Cached {
    uint64_t generation = 0;
    const Analysis* analysis = nullptr;
    std::shared_ptr<const runtime::Inspector> inspector;
    std::shared_ptr<const StateView> initial;
    std::shared_ptr<const StateView> last_run;
    int last_run_id = 0;  // the run last_run shows
    std::string unavailable;
  };
  std::map<std::string, Cached> cache_;  // by URI
};

}  // namespace yagi::lsp
