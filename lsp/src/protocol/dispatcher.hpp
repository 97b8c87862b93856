#pragma once

// Routes JSON-RPC messages to registered handlers and owns the LSP lifecycle:
// initialize / initialized / shutdown / exit, position-encoding negotiation and cancellation.
// Knows nothing of YAGI: the server layer registers its methods and capabilities.

#include <functional>
#include <map>
#include <set>
#include <string>

#include "protocol/jsonrpc.hpp"
#include "protocol/timers.hpp"

namespace yagi::lsp::protocol {

enum class PositionEncoding { kUtf8, kUtf16, kUtf32 };

/// "utf-8", "utf-16", "utf-32".
const char* encoding_name(PositionEncoding encoding);

class Dispatcher {
 public:
  using Sender = std::function<void(const json&)>;
  using RequestHandler = std::function<json(const json& params)>;
  using NotificationHandler = std::function<void(const json& params)>;
  /// Returns the server capabilities (positionEncoding is added by the dispatcher).
  using InitializeHandler = std::function<json(const json& params, PositionEncoding encoding)>;

  explicit Dispatcher(Sender send) : send_(std::move(send)) {}

  void on_initialize(InitializeHandler handler) { initialize_ = std::move(handler); }
  void on_request(const std::string& method, RequestHandler handler);
  void on_notification(const std::string& method, NotificationHandler handler);

  /// Handles one message. Never throws: failures become error responses or log lines.
  void handle(const json& message);

  /// Marks a request id as cancelled; if that request has not run yet it answers
  /// RequestCancelled when it comes up.
  void cancel(const json& id);

  /// Sends a notification to the client.
  void notify(const std::string& method, json params) {
    send_(make_notification(method, std::move(params)));
  }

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

  Sender send_;
  InitializeHandler initialize_;
  std::map<std::string, RequestHandler> requests_;
  std::map<std::string, NotificationHandler> notifications_;
  std::set<std::string> cancelled_;  // ids, dumped as JSON text
  Timers timers_;
  PositionEncoding encoding_ = PositionEncoding::kUtf16;
  bool initialized_ = false;
  bool shutdown_ = false;
  bool exited_ = false;
};

}  // namespace yagi::lsp::protocol
