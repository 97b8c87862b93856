#include "protocol/timers.hpp"

namespace yagi::lsp::protocol {

void Timers::schedule(const std::string& key, std::chrono::milliseconds delay,
                      std::function<void()> task) {
  tasks_[key] = Task{Clock::now() + delay, std::move(task)};
}

std::optional<Timers::Clock::time_point> Timers::next_deadline() const {
  std::optional<Clock::time_point> earliest;
  for (const auto& [key, task] : tasks_) {
    if (!earliest || task.deadline < *earliest) earliest = task.deadline;
  }
  return earliest;
}

void Timers::run_due(Clock::time_point now) {
  while (true) {
    auto due = tasks_.end();
    for (auto it = tasks_.begin(); it != tasks_.end(); ++it) {
      if (it->second.deadline <= now &&
          (due == tasks_.end() || it->second.deadline < due->second.deadline)) {
        due = it;
      }
    }
    if (due == tasks_.end()) return;
    std::function<void()> run = std::move(due->second.run);
    tasks_.erase(due);
    run();
  }
}

}  // namespace yagi::lsp::protocol
