#pragma once

// Routes JSON-RPC messages to registered handlers and owns the LSP lifecycle:
// initialize / initialized / shutdown / exit, position-encoding negotiation and cancellation.
// Knows nothing of YAGI: the server layer registers its methods and capabilities.
//
// Threads: handlers run on the message loop's thread. Sending (notify(), request(), and
// answering a PendingRequest) is thread-safe, so a worker thread may report progress and
// answer a deferred request while the loop goes on serving other requests.

#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>

#include "protocol/jsonrpc.hpp"
#include "protocol/timers.hpp"

namespace yagi::lsp::protocol {

enum class PositionEncoding { kUtf8, kUtf16, kUtf32 };

namespace detail {
struct Channel;
}

/// A request whose answer comes later, possibly from another thread (a deferred response).
/// It answers exactly once; if it is destroyed unanswered it answers InternalError.
class PendingRequest {
 public:
  ~PendingRequest();
  PendingRequest(const PendingRequest&) = delete;
  PendingRequest& operator=(const PendingRequest&) = delete;

  const json& id() const { return id_; }
  /// Sends the result; false (and nothing sent) when already answered. Thread-safe.
  bool respond(json result);
  /// Sends an error; false when already answered. Thread-safe.
  bool fail(ErrorCode code, const std::string& message);
  bool answered() const;
  /// `hook` runs on the message loop's thread when a `$/cancelRequest` names this request
  /// while it is unanswered (at once if one already did). The request must still be
  /// answered: the hook only asks the work to stop.
  void on_cancel(std::function<void()> hook);
  /// A `$/cancelRequest` named this request.
  bool cancelled() const;

 private:
  friend class Dispatcher;
  PendingRequest(std::shared_ptr<detail::Channel> channel, json id)
      : channel_(std::move(channel)), id_(std::move(id)) {}
  bool answer(json message);
  void cancel();

  std::shared_ptr<detail::Channel> channel_;
  json id_;
  mutable std::mutex mutex_;
  bool answered_ = false;
  bool cancelled_ = false;
  std::function<void()> cancel_hook_;
};

/// "utf-8", "utf-16", "utf-32".
const char* encoding_name(PositionEncoding encoding);

class Dispatcher {
 public:
  /// Writes one serialized message (JSON text) to the client.
  using Sender = std::function<void(const std::string& message)>;
  using RequestHandler = std::function<json(const json& params)>;
  /// Answers through `reply`, now or later from any thread; throwing before answering
  /// answers the error, like a RequestHandler.
  using DeferredHandler =
      std::function<void(const json& params, std::shared_ptr<PendingRequest> reply)>;
  /// The client's answer to a request of the server: `result`, or `error` when it is not null.
  using ResponseHandler = std::function<void(const json& result, const json& error)>;
  using NotificationHandler = std::function<void(const json& params)>;
  /// Returns the server capabilities (positionEncoding is added by the dispatcher).
  using InitializeHandler = std::function<json(const json& params, PositionEncoding encoding)>;

  explicit Dispatcher(Sender send);

  void on_initialize(InitializeHandler handler) { initialize_ = std::move(handler); }
  void on_request(const std::string& method, RequestHandler handler);
  void on_deferred_request(const std::string& method, DeferredHandler handler);
  void on_notification(const std::string& method, NotificationHandler handler);

  /// Handles one message. Never throws: failures become error responses or log lines.
  void handle(const json& message);

  /// Marks a request id as cancelled; if that request has not run yet it answers
  /// RequestCancelled when it comes up; if it is a deferred request not answered yet, its
  /// cancel hook runs.
  void cancel(const json& id);

  /// Sends a notification to the client. Thread-safe.
  void notify(const std::string& method, json params);
  /// The same with `params` already serialized (JSON text the caller vouches for), for large
  /// notifications the server assembles from cached pieces. Thread-safe.
  void notify_serialized(const std::string& method, const std::string& params);
  /// Sends a request to the client (ids "yagi-lsp/1", "yagi-lsp/2", ...); `on_response` runs
  /// on the message loop's thread when the answer comes. Thread-safe.
  void request(const std::string& method, json params, ResponseHandler on_response);

  /// Deferred work on the message thread (the loop runs it between messages). Nothing runs
  /// after `shutdown`.
  Timers& timers() { return timers_; }

  PositionEncoding encoding() const { return encoding_; }
  bool exited() const { return exited_; }
  /// 0 when `exit` came after `shutdown`, else 1.
  int exit_code() const { return shutdown_ ? 0 : 1; }

 private:
  void handle_request(const Message& message);
  void handle_notification(const Message& message);
  json initialize(const json& params);

  void send(const json& message);
  void handle_response(const json& value, const Message& message);

  std::shared_ptr<detail::Channel> channel_;
  InitializeHandler initialize_;
  std::map<std::string, RequestHandler> requests_;
  std::map<std::string, DeferredHandler> deferred_;
  std::map<std::string, NotificationHandler> notifications_;
  std::set<std::string> cancelled_;  // ids, dumped as JSON text
  Timers timers_;
  PositionEncoding encoding_ = PositionEncoding::kUtf16;
  bool initialized_ = false;
  bool shutdown_ = false;
  bool exited_ = false;
};

}  // namespace yagi::lsp::protocol
