#pragma once

// Ctrl-C (SIGINT) and SIGTERM stop a run at its next step instead of killing the process, so
// the database keeps its last completed step, the state can still be printed, and a console
// session goes on.

#include <atomic>

namespace yagi::cli {

/// Set by the handler while an InterruptGuard is alive; pass it as RunOptions::cancel.
std::atomic<bool>& interrupted();

/// Installs the handlers (and clears the flag) for its lifetime.
class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

 private:
  void (*previous_int_)(int);
  void (*previous_term_)(int);
};

}  // namespace yagi::cli
