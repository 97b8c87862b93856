#pragma once

// `--backend sim:FILE.json`: a deterministic scripted robot for tests and demos. The first
// answer whose regex matches a signal (std::regex_search) answers it; events come after a
// given step or when a matching signal executes. sim_script.hpp holds the file format.

#include <string>
#include <vector>

#include "sim_script.hpp"
#include "yagi/runtime/system_interface.hpp"

namespace yagi::runtime::backends {

class SimSystemInterface : public SystemInterface {
 public:
  explicit SimSystemInterface(SimScript script);

  SignalResult execute(const SignalRequest& request) override;
  std::vector<ExogenousEvent> poll_events(uint64_t step) override;

  /// Every signal executed so far, in order.
  const std::vector<std::string>& signals() const { return signals_; }

 private:
  void queue_signal_events(const std::string& signal);

  SimScript script_;
  std::vector<uint64_t> answer_uses_;   // per answer: how often it answered
  std::vector<uint64_t> event_uses_;    // per event: how often it was queued
  std::vector<ExogenousEvent> queued_;  // on_signal events awaiting the next poll
  std::vector<std::string> signals_;
};

}  // namespace yagi::runtime::backends
