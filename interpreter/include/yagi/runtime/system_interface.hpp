#pragma once

// The system interface (spec 8.7): the interpreter talks to the robot only through this, and
// it has exactly two duties — execute an action's signal (returning a setting action's
// external bindings), and deliver exogenous events. Implementations are plug-ins: console,
// sim (scripted), process (JSON lines over a child's stdio) and shared-library plug-ins.
// docs/system-interface.md documents the contract and each backend.

#include <atomic>
#include <cstdint>
#include <istream>
#include <map>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace yagi::runtime {

/// One executed primitive action's signal, sent to the robot.
struct SignalRequest {
  uint64_t step = 0;                   // online transition step that executes the action
  std::string action;                  // the action's name
  std::vector<std::string> arguments;  // its argument values, by position
  std::string signal;                  // the evaluated `signal:` value
  std::vector<std::string> externals;  // a setting action's external variables, with `$`,
                                       // in declaration order; empty for other actions
};

/// The robot's answer. For a setting action, `bindings` maps every external variable (with
/// `$`) to its value; a missing variable or `ok == false` makes the action fail (spec 8.4).
struct SignalResult {
  bool ok = true;
  std::string error;  // why it failed, for the failure report
  std::map<std::string, std::string> bindings;
};

/// An event the robot reports: a name and parameter values, given either by parameter name
/// (with `$`) or by position (spec 8.6).
struct ExogenousEvent {
  std::string name;
  std::vector<std::pair<std::string, std::string>> by_name;
  std::vector<std::string> by_position;
  bool positional = false;
};

class SystemInterface {
 public:
  virtual ~SystemInterface() = default;

  /// Duty 1: execute a signal. Called only online (never while planning a search). May block
  /// (a real robot); must return, with ok == false and a message, on a timeout or an error.
  virtual SignalResult execute(const SignalRequest& request) = 0;

  /// Duty 2: the events that arrived since the last call, first come first served. Called
  /// after every online transition step with that step's number; never blocks.
  virtual std::vector<ExogenousEvent> poll_events(uint64_t step) = 0;
};

/// Creates a backend from a `--backend` specification: "console", "sim:FILE.json",
/// "process:COMMAND", "plugin:PATH.so[:CONFIG]", "ros:MAPPING.json" (the ROS plug-in that
/// ships with yagi, docs/ros.md). Throws std::runtime_error with a clear
/// message for an unknown kind or a backend that cannot start. `cancel` (the run's
/// RunOptions::cancel) lets a backend that waits for its robot give up as soon as it is set:
/// the `process:` backend then fails the action with "cancelled" instead of waiting out its
/// timeout.
std::unique_ptr<SystemInterface> make_system_interface(const std::string& spec,
                                                       const std::atomic<bool>* cancel = nullptr);

/// Where the `console` backend reads answers and writes signals and prompts, for embedders
/// that must keep the process's stdin and stdout (a language server's channel) untouched.
struct ConsoleStreams {
  std::istream* input = nullptr;
  std::ostream* signals = nullptr;
  std::ostream* prompts = nullptr;
};

/// Like make_system_interface(spec, cancel), with the `console` backend on `console`'s streams.
std::unique_ptr<SystemInterface> make_system_interface(const std::string& spec,
                                                       const ConsoleStreams& console,
                                                       const std::atomic<bool>* cancel = nullptr);

/// The sim scenario beside a program, by the samples' convention: `NAME.sim.json` in the
/// directory of `NAME.y` (`elevator.y` → `elevator.sim.json`). nullopt when there is none.
std::optional<std::string> scenario_beside(const std::string& program_path);

}  // namespace yagi::runtime

/// The factory a `plugin:PATH.so` shared library exports (C linkage, so no name mangling).
/// `config` is the text after the path's second colon, or "" when absent. Returns nullptr
/// (and may write `error`, up to `error_size` bytes) when it cannot start.
extern "C" {
using yagi_create_system_interface_fn = yagi::runtime::SystemInterface* (*)(const char* config,
                                                                            char* error,
                                                                            unsigned error_size);
}
#define YAGI_SYSTEM_INTERFACE_FACTORY "yagi_create_system_interface"
