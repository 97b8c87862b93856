#include "sim_backend.hpp"

#include <utility>

namespace yagi::runtime::backends {

namespace {

bool used_up(const std::optional<uint64_t>& times, uint64_t uses) {
  return times && uses >= *times;
}

}  // namespace

SimSystemInterface::SimSystemInterface(SimScript script)
    : script_(std::move(script)),
      answer_uses_(script_.answers.size(), 0),
      event_uses_(script_.events.size(), 0) {}

void SimSystemInterface::queue_signal_events(const std::string& signal) {
  for (size_t i = 0; i < script_.events.size(); ++i) {
    const SimEvent& scripted = script_.events[i];
    std::smatch groups;
    if (!scripted.on_signal || used_up(scripted.times, event_uses_[i]) ||
        !std::regex_search(signal, groups, scripted.on_signal->regex)) {
      continue;
    }
    ++event_uses_[i];
    ExogenousEvent event = scripted.event;
    for (auto& [parameter, value] : event.by_name) value = substitute_groups(value, groups);
    for (std::string& value : event.by_position) value = substitute_groups(value, groups);
    queued_.push_back(std::move(event));
  }
}

SignalResult SimSystemInterface::execute(const SignalRequest& request) {
  signals_.push_back(request.signal);
  queue_signal_events(request.signal);
  for (size_t i = 0; i < script_.answers.size(); ++i) {
    const SimAnswer& answer = script_.answers[i];
    std::smatch groups;
    if (used_up(answer.times, answer_uses_[i]) ||
        !std::regex_search(request.signal, groups, answer.match.regex)) {
      continue;
    }
    ++answer_uses_[i];
    if (answer.error) return SignalResult{false, *answer.error, {}};
    SignalResult result;
    for (const auto& [variable, value] : answer.bind) {
      result.bindings[variable] = substitute_groups(value, groups);
    }
    return result;
  }
  // An action without external variables needs no answer: the scripted robot just does it.
  if (request.externals.empty()) return SignalResult{};
  return SignalResult{false, "sim: no answer matches signal '" + request.signal + "'", {}};
}

std::vector<ExogenousEvent> SimSystemInterface::poll_events(uint64_t step) {
  // Events raised by signals arrived during the step, so they come before the scheduled ones.
  std::vector<ExogenousEvent> events = std::exchange(queued_, {});
  for (size_t i = 0; i < script_.events.size(); ++i) {
    const SimEvent& scripted = script_.events[i];
    if (scripted.after_step && event_uses_[i] == 0 && *scripted.after_step <= step) {
      event_uses_[i] = 1;
      events.push_back(scripted.event);
    }
  }
  return events;
}

}  // namespace yagi::runtime::backends
