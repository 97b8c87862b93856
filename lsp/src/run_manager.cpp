#include "run_manager.hpp"

#include <chrono>
#include <sstream>
#include <streambuf>

#include "protocol/log.hpp"
#include "yagi/frontend/overlay_loader.hpp"
#include "yagi/runtime/interpreter.hpp"
#include "yagi/runtime/system_interface.hpp"

namespace yagi::lsp {
namespace {

using protocol::ErrorCode;
using protocol::RequestError;

/// Sends what the program prints (`F;`) as yagi/runOutput, one notification per line.
class OutputBuffer : public std::streambuf {
 public:
  OutputBuffer(protocol::Dispatcher& dispatcher, int run_id)
      : dispatcher_(dispatcher), run_id_(run_id) {}
  ~OutputBuffer() override { flush_line(); }
  OutputBuffer(const OutputBuffer&) = delete;
  OutputBuffer& operator=(const OutputBuffer&) = delete;

  void flush_line() {
    if (line_.empty()) return;
    dispatcher_.notify("yagi/runOutput", {{"runId", run_id_}, {"text", line_}});
    line_.clear();
  }

 protected:
  int_type overflow(int_type c) override {
    if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
    line_ += traits_type::to_char_type(c);
    if (c == '\n') flush_line();
    return c;
  }

 private:
  protocol::Dispatcher& dispatcher_;
  int run_id_;
  std::string line_;
};

/// Discards what is written (the console backend's signal lines: the trace carries them).
class NullBuffer : public std::streambuf {
 protected:
  int_type overflow(int_type c) override { return traits_type::not_eof(c); }
};

json failure_json(const frontend::Program& program, const runtime::Failure& failure,
                  Encoding encoding) {
  auto location = [&](const SourceRange& range) -> json {
    if (!range.valid() || range.file >= program.sources.size()) return nullptr;
    return to_location(program, range, encoding);
  };
  json stack = json::array();
  for (const runtime::StackFrame& frame : failure.stack) {
    stack.push_back({{"description", frame.description}, {"location", location(frame.call_site)}});
  }
  return json{
      {"message", failure.message}, {"location", location(failure.range)}, {"stack", stack}};
}

/// One run's progress, sent as `$/progress` with `token` once the token is usable.
class Progress {
 public:
  Progress(protocol::Dispatcher& dispatcher, json token, const std::atomic<bool>& ready)
      : dispatcher_(dispatcher), token_(std::move(token)), ready_(ready) {}

  void update(uint64_t actions, uint64_t states, bool force = false) {
    const auto now = std::chrono::steady_clock::now();
    if (!force && now - last_ < std::chrono::milliseconds(200)) return;
    last_ = now;
    if (token_.is_null() || !ready_.load()) return;
    const std::string message = text(actions, states);
    if (!begun_) {
      begun_ = true;
      send({{"kind", "begin"}, {"title", "YAGI run"}, {"cancellable", true}, {"message", message}});
    } else {
      send({{"kind", "report"}, {"message", message}});
    }
  }

  void end(uint64_t actions, uint64_t states) {
    if (token_.is_null() || !ready_.load()) return;
    if (!begun_) update(actions, states, true);
    send({{"kind", "end"}, {"message", text(actions, states)}});
  }

 private:
  static std::string text(uint64_t actions, uint64_t states) {
    return std::to_string(actions) + " action" + (actions == 1 ? "" : "s") + ", " +
           std::to_string(states) + " search state" + (states == 1 ? "" : "s");
  }
  void send(json value) {
    dispatcher_.notify("$/progress", {{"token", token_}, {"value", std::move(value)}});
  }

  protocol::Dispatcher& dispatcher_;
  json token_;
  const std::atomic<bool>& ready_;
  bool begun_ = false;
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace

RunManager::~RunManager() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (active_) active_->cancel = true;
  }
  if (worker_.joinable()) worker_.join();
}

bool RunManager::running() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return active_ && !active_->done;
}

void RunManager::start(RunJob job, std::shared_ptr<protocol::PendingRequest> reply) {
  std::shared_ptr<Active> active;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (active_ && !active_->done) {
      throw RequestError(
          ErrorCode::kRequestFailed,
          "run " + std::to_string(active_->run_id) + " is still going; stop it first (yagi.stop)");
    }
    active = std::make_shared<Active>();
    active->run_id = next_run_++;
    active_ = active;
  }
  if (worker_.joinable()) worker_.join();  // the previous run has finished

  json token = job.progress_token;
  if (!token.is_null()) {
    active->progress_ready = true;
  } else if (job.create_progress) {
    token = "yagi-run-" + std::to_string(next_token_++);
    std::weak_ptr<Active> weak = active;
    dispatcher_.request("window/workDoneProgress/create", {{"token", token}},
                        [weak](const json&, const json& error) {
                          if (auto a = weak.lock(); a && error.is_null()) a->progress_ready = true;
                        });
  }
  reply->on_cancel([weak = std::weak_ptr<Active>(active)] {
    if (auto a = weak.lock()) a->cancel = true;
  });
  worker_ = std::thread(&RunManager::work, this, std::move(job), std::move(reply), active,
                        std::move(token));
}

bool RunManager::stop(std::optional<int> run_id) {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (!active_ || active_->done || (run_id && *run_id != active_->run_id)) return false;
  active_->cancel = true;
  return true;
}

std::shared_ptr<const LastRun> RunManager::last_run(const std::string& uri) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  const auto it = last_runs_.find(uri);
  return it == last_runs_.end() ? nullptr : it->second;
}

void RunManager::work(RunJob job, std::shared_ptr<protocol::PendingRequest> reply,
                      std::shared_ptr<Active> active, json token) {
  const int run_id = active->run_id;
  json result{{"runId", run_id}, {"backend", job.backend}, {"seed", job.seed}};
  json finished{{"runId", run_id}};
  auto finish = [&](bool ok, bool cancelled, uint64_t steps, json failure) {
    for (json* out : {&result, &finished}) {
      (*out)["ok"] = ok;
      (*out)["cancelled"] = cancelled;
      (*out)["steps"] = steps;
      if (!failure.is_null()) (*out)["failure"] = failure;
    }
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      active->done = true;
    }
    dispatcher_.notify("yagi/runFinished", finished);
    reply->respond(result);
  };

  try {
    frontend::FileSystemLoader disk;
    frontend::OverlayLoader overlay(disk);
    for (const auto& [path, text] : job.texts) overlay.set(path, text);
    const frontend::Program program = frontend::load_program(job.path, overlay);
    DiagnosticList diagnostics = program.diagnostics;
    const sema::SemanticModel model = sema::analyze(program, diagnostics);
    if (!program.loaded || diagnostics.has_errors()) {
      finish(false, false, 0,
             {{"message", "the program has errors; nothing was run"},
              {"location", nullptr},
              {"stack", json::array()}});
      return;
    }

    std::istringstream no_input;
    NullBuffer null_buffer;
    std::ostream discard(&null_buffer);
    std::unique_ptr<runtime::SystemInterface> system = runtime::make_system_interface(
        job.backend, {&no_input, &discard, &discard}, &active->cancel);

    OutputBuffer output_buffer(dispatcher_, run_id);
    std::ostream output(&output_buffer);
    Progress progress(dispatcher_, token, active->progress_ready);
    uint64_t actions = 0;
    uint64_t search_now = 0;  // states expanded by the search going on
    std::optional<runtime::Interpreter> interpreter;
    auto search_states = [&] {
      return (interpreter ? interpreter->search_states() : 0) + search_now;
    };

    runtime::RunOptions options;
    options.seed = job.seed;
    options.choice = job.choose_first ? runtime::ChoiceMode::kFirst : runtime::ChoiceMode::kRandom;
    options.max_steps = job.max_steps;
    options.timeout_seconds = job.timeout_seconds;
    options.search_max_states = job.search_max_states;
    options.output = &output;
    options.cancel = &active->cancel;
    options.warning = [&](const std::string& message) {
      dispatcher_.notify("yagi/runOutput",
                         {{"runId", run_id}, {"text", "warning: " + message + "\n"}});
    };
    options.trace = [&](const runtime::TraceEntry& entry) {
      ++actions;
      search_now = 0;
      if (actions <= kMaxTraceNotifications) {
        json arguments = json::array();
        for (const runtime::Value& v : entry.arguments) arguments.push_back(v);
        json trace{{"runId", run_id},
                   {"step", entry.step},
                   {"action", entry.action},
                   {"arguments", arguments}};
        if (entry.signal) trace["signal"] = *entry.signal;
        if (!entry.bindings.empty()) trace["bindings"] = entry.bindings;
        dispatcher_.notify("yagi/runTrace", trace);
      } else if (actions == kMaxTraceNotifications + 1) {
        dispatcher_.notify("yagi/runOutput",
                           {{"runId", run_id},
                            {"text", "(the trace is not shown beyond " +
                                         std::to_string(kMaxTraceNotifications) + " actions)\n"}});
      }
      progress.update(actions, search_states());
    };
    options.progress = [&](const runtime::SearchProgress& p) {
      search_now = p.expanded;
      progress.update(actions, search_states());
    };

    json started{{"runId", run_id}, {"uri", job.uri}, {"backend", job.backend}, {"seed", job.seed}};
    if (job.procedure) started["procedure"] = *job.procedure;
    dispatcher_.notify("yagi/runStarted", started);
    progress.update(0, 0, true);

    interpreter.emplace(program, model, *system, std::move(options));
    runtime::Outcome outcome = interpreter->run();
    if (outcome.ok && job.procedure) outcome = interpreter->call(*job.procedure, job.arguments);
    output_buffer.flush_line();
    search_now = 0;
    progress.end(actions, search_states());

    auto last = std::make_shared<LastRun>();
    last->run_id = run_id;
    last->uri = job.uri;
    last->ok = outcome.ok;
    last->cancelled = !outcome.ok && active->cancel.load();
    last->steps = interpreter->steps();
    const runtime::Inspector inspector(program, model);
    const std::vector<runtime::RelationSchema>& relations = inspector.relations();
    for (size_t i = 0; i < relations.size(); ++i) {
      last->relations[relations[i].name] = interpreter->state().relation(i);
    }
    last->globals = interpreter->globals();
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      last_runs_[job.uri] = last;
    }
    json failure;
    if (!outcome.ok && !last->cancelled && outcome.failure) {
      failure = failure_json(program, *outcome.failure, job.encoding);
    }
    finish(outcome.ok, last->cancelled, last->steps, failure);
  } catch (const std::exception& error) {  // a backend that cannot start, the store
    protocol::log_line("run " + std::to_string(run_id) + " failed: " + error.what());
    finish(false, false, 0,
           {{"message", error.what()}, {"location", nullptr}, {"stack", json::array()}});
  }
}

}  // namespace yagi::lsp
