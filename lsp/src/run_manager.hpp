#pragma once

// Runs started from the editor (`yagi.run`): one at a time, on a worker thread, so the message
// loop goes on answering hover, completion and changes while a program runs. The worker loads
// its own copy of the program (from the open buffers at the time of the request), runs it
// against the chosen backend within the run's limits, streams the trace and the program's
// output as notifications, reports `$/progress`, and answers the request when the run ends;
// the final state is kept per document for hover, yagi.state and yagi.evaluate.
//
// Neither the run nor a backend can touch the language server's channel: main() moves the
// protocol off fds 0 and 1 (stdin reads /dev/null, stdout goes to stderr), and the `console`
// backend gets an empty input (a setting action fails: "no answer ... (end of input)").

#include <atomic>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "convert.hpp"
#include "program_state.hpp"
#include "protocol/dispatcher.hpp"

namespace yagi::lsp {

struct RunJob {
  std::string uri;
  std::string path;                          // the document's path (the program's root)
  std::map<std::string, std::string> texts;  // every open buffer by path (the overlay)
  std::optional<std::string> procedure;
  std::vector<std::string> arguments;
  std::string backend;  // a --backend specification
  uint64_t seed = 0;
  bool choose_first = false;
  uint64_t max_steps = 100000;
  double timeout_seconds = 60;
  uint64_t search_max_states = 1000000;
  json progress_token;           // the client's workDoneToken, or null
  bool create_progress = false;  // no token given, but the client supports window.workDoneProgress
  Encoding encoding = Encoding::kUtf16;
};

class RunManager {
 public:
  /// Trace notifications per run; beyond this the run goes on silently (one runOutput line
  /// says so), so a long loop cannot flood the editor.
  static constexpr uint64_t kMaxTraceNotifications = 10000;

  explicit RunManager(protocol::Dispatcher& dispatcher) : dispatcher_(dispatcher) {}
  /// Stops a run still going and waits for it.
  ~RunManager();
  RunManager(const RunManager&) = delete;
  RunManager& operator=(const RunManager&) = delete;

  /// Starts `job`; `reply` is answered when it ends. Throws RequestError (RequestFailed) when
  /// a run is already going. Called on the message loop's thread.
  void start(RunJob job, std::shared_ptr<protocol::PendingRequest> reply);
  /// Asks the current run to stop (any run when `run_id` is absent); false when no such run.
  bool stop(std::optional<int> run_id);
  /// The final state of the last finished run of `uri`, or null.
  std::shared_ptr<const LastRun> last_run(const std::string& uri) const;
  /// A run is going.
  bool running() const;

 private:
  struct Active {
    int run_id = 0;
    std::atomic<bool> cancel{false};
    std::atomic<bool> done{false};
    std::atomic<bool> progress_ready{false};
  };

  void work(RunJob job, std::shared_ptr<protocol::PendingRequest> reply,
            std::shared_ptr<Active> active, json token);

  protocol::Dispatcher& dispatcher_;
  mutable std::mutex mutex_;  // guards active_ and last_runs_
  std::shared_ptr<Active> active_;
  std::map<std::string, std::shared_ptr<const LastRun>> last_runs_;
  std::thread worker_;
  int next_run_ = 1;
  int next_token_ = 1;
};

}  // namespace yagi::lsp
