#pragma once

// A child `/bin/sh -c COMMAND` with its stdin and stdout on pipes (stderr is inherited, so a
// robot's log lines reach the terminal). Every operation has a deadline, writing never raises
// SIGPIPE, and the destructor always reaps the child: no hangs, no zombies.

#include <sys/types.h>

#include <chrono>
#include <string>
#include <string_view>

namespace yagi::runtime::backends {

class ChildProcess {
 public:
  using Clock = std::chrono::steady_clock;

  /// Starts the child in its own process group. Throws std::runtime_error if it cannot.
  explicit ChildProcess(const std::string& command);
  /// Stops the child with a short grace period (see stop()).
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  enum class Io {
    kOk,       // done / data appended
    kTimeout,  // the deadline passed first
    kClosed,   // the child closed its end (exited, or closed stdin/stdout)
  };

  /// Writes all of `data` before `deadline`.
  Io write(std::string_view data, Clock::time_point deadline);
  /// Waits until `deadline` (the past: don't wait) for output and appends what arrived.
  Io read(std::string& buffer, Clock::time_point deadline);

  /// How the child ended, after waiting up to `wait` for it: "exit status 3",
  /// "killed by signal 9", or "still running".
  std::string status(std::chrono::milliseconds wait);

  /// Closes the child's stdin (a well-behaved robot exits on end of input), waits up to
  /// `grace`, then sends SIGTERM to its process group and, if that is ignored, SIGKILL.
  void stop(std::chrono::milliseconds grace);

 private:
  /// Whether the child has exited, observed without reaping it: until stop() reaps it, its
  /// zombie keeps the process group id from being reused, so signalling the group is safe.
  bool exited();
  void wait_for_exit(std::chrono::milliseconds wait);

  pid_t pid_ = -1;
  int to_child_ = -1;
  int from_child_ = -1;
  bool exited_ = false;
  bool reaped_ = false;
  int exit_code_ = 0;    // siginfo si_code: CLD_EXITED, CLD_KILLED, ...
  int exit_status_ = 0;  // the exit status or the signal number
};

}  // namespace yagi::runtime::backends
