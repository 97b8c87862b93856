#pragma once

// `--backend process:COMMAND`: the robot is a child process speaking JSON lines on its stdin
// and stdout (process_protocol.hpp). No reader thread: execute() reads until its reply
// arrives (queueing events that come first), poll_events() drains what is already there.

#include <atomic>
#include <chrono>
#include <iosfwd>
#include <string>
#include <vector>

#include "child_process.hpp"
#include "yagi/runtime/system_interface.hpp"

namespace yagi::runtime::backends {

struct ProcessOptions {
  std::string command;
  std::chrono::milliseconds timeout{30000};   // per signal, until its reply
  std::chrono::milliseconds grace{2000};      // on shutdown, between closing stdin and SIGTERM
  std::ostream* warnings = nullptr;           // bad lines outside execute(); nullptr: std::cerr
  const std::atomic<bool>* cancel = nullptr;  // set: execute() stops waiting for the reply
};

/// Options from the text after `process`: `[timeout=S,grace=S]:COMMAND` or `:COMMAND`.
/// Without a timeout option, YAGI_PROCESS_TIMEOUT (seconds) applies, else 30 s. Throws
/// std::runtime_error on a malformed specification.
ProcessOptions parse_process_spec(const std::string& after_kind);

class ProcessSystemInterface : public SystemInterface {
 public:
  explicit ProcessSystemInterface(ProcessOptions options);
  ~ProcessSystemInterface() override;

  SignalResult execute(const SignalRequest& request) override;
  std::vector<ExogenousEvent> poll_events(uint64_t step) override;

 private:
  /// The next complete line, reading until `deadline`; false on timeout or end of output.
  bool next_line(std::string& line, ChildProcess::Clock::time_point deadline);
  std::string exited_message();
  void warn(const std::string& message);

  ProcessOptions options_;
  ChildProcess child_;
  std::string buffer_;  // output read but not yet split into lines
  bool output_closed_ = false;
  std::vector<ExogenousEvent> events_;
  uint64_t next_id_ = 1;
};

}  // namespace yagi::runtime::backends
