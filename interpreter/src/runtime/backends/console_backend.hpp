#pragma once

// `--backend console`: a person (or a pipe) is the robot. Signals and prompts go to the
// transcript stream, answers come one line per external variable from the input stream, and
// `:event NAME value…` typed at a prompt reports an event.

#include <istream>
#include <ostream>
#include <string>
#include <vector>

#include "yagi/runtime/system_interface.hpp"

namespace yagi::runtime::backends {

class ConsoleSystemInterface : public SystemInterface {
 public:
  /// `signals` receives one line per executed signal, `prompts` the "$color? " prompts. The
  /// streams are not owned and must outlive the backend.
  ConsoleSystemInterface(std::istream& input, std::ostream& signals, std::ostream& prompts);

  SignalResult execute(const SignalRequest& request) override;
  std::vector<ExogenousEvent> poll_events(uint64_t step) override;

 private:
  std::istream& input_;
  std::ostream& signals_;
  std::ostream& prompts_;
  std::vector<ExogenousEvent> events_;
};

/// Parses the text after `:event` — `NAME value…`, values separated by blanks, a value with
/// blanks written in double quotes (no escapes, like YAGI strings). Returns an error message,
/// or "" with `event` filled in.
std::string parse_console_event(const std::string& text, ExogenousEvent& event);

}  // namespace yagi::runtime::backends
