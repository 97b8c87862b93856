#pragma once

// Offline planning for `search` (spec 8.5): breadth-first over the machine's transitions,
// counted in primitive actions, alternatives in the fixed order, and duplicate configurations
// (same continuation, relations and bindings) expanded once.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <vector>

#include "choosers.hpp"
#include "machine.hpp"
#include "program_info.hpp"
#include "yagi/runtime/interpreter.hpp"

namespace yagi::runtime::engine {

struct SearchLimits {
  uint64_t max_states = 0;  // expanded configurations; 0 = unlimited
  std::chrono::steady_clock::time_point run_start;
  double timeout_seconds = 0;  // of the whole run; 0 = none
  const std::atomic<bool>* cancel = nullptr;
  std::function<void(const SearchProgress&)> progress;  // called about every 0.5 s
};

struct Plan {
  std::vector<PlanStep> steps;  // every decision and action, in execution order
  uint64_t actions = 0;
  uint64_t expanded = 0;
};

/// Plans from `start`, whose continuation is the search body and whose activation stack is
/// just the search's own activation. Throws ExecError (located at `at`) when there is no
/// plan, a limit is hit, or a setting action is reached.
Plan find_plan(const ProgramInfo& info, Config start, const SearchLimits& limits,
               const SourceRange& at);

}  // namespace yagi::runtime::engine
