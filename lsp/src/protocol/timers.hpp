#pragma once

// Deferred work on the message thread, keyed so that scheduling a key again replaces its
// earlier deadline: the debounce of semantic diagnostics ("publish 150 ms after the last
// edit"). The message loop sleeps until the earliest deadline and runs what is due between
// messages, never while one is waiting. Single-threaded: only the message thread uses it.

#include <chrono>
#include <functional>
#include <map>
#include <optional>
#include <string>

namespace yagi::lsp::protocol {

class Timers {
 public:
  using Clock = std::chrono::steady_clock;

  /// Runs `task` once `delay` has passed, replacing any task scheduled under `key`.
  void schedule(const std::string& key, std::chrono::milliseconds delay,
                std::function<void()> task);
  void cancel(const std::string& key) { tasks_.erase(key); }
  bool pending(const std::string& key) const { return tasks_.count(key) != 0; }

  /// The earliest deadline, or nullopt when nothing is scheduled.
  std::optional<Clock::time_point> next_deadline() const;
  /// Runs (and removes) every task due at `now`, earliest first; tasks may schedule others.
  void run_due(Clock::time_point now);

 private:
  struct Task {
    Clock::time_point deadline;
    std::function<void()> run;
  };
  std::map<std::string, Task> tasks_;
};

}  // namespace yagi::lsp::protocol
