#include "protocol/dispatcher.hpp"

#include "protocol/log.hpp"

namespace yagi::lsp::protocol {

namespace detail {

/// What the message loop's thread and worker threads share: the sender (one message at a
/// time), the deferred requests not answered yet, and the server's requests awaiting answers.
struct Channel {
  explicit Channel(Dispatcher::Sender s) : sender(std::move(s)) {}

  // Bytes that are not UTF-8 (a file in Latin-1, a hostile string) become U+FFFD rather than
  // an exception that would lose the message.
  void send(const json& message) {
    send_text(message.dump(-1, ' ', false, json::error_handler_t::replace));
  }
  void send_text(const std::string& text) {
    const std::lock_guard<std::mutex> lock(send_mutex);
    sender(text);
  }

  Dispatcher::Sender sender;
  std::mutex send_mutex;
  std::mutex mutex;  // guards the maps and the counter
  std::map<std::string, std::weak_ptr<PendingRequest>> in_flight;  // by id, dumped
  std::map<std::string, Dispatcher::ResponseHandler> awaiting;     // by id, dumped
  uint64_t next_request = 1;
};

}  // namespace detail

// ------------------------------------------------------------------ deferred requests

PendingRequest::~PendingRequest() {
  if (!answered()) {
    answer(make_error(id_, ErrorCode::kInternalError, "the request was dropped unanswered"));
  }
}

bool PendingRequest::answer(json message) {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (answered_) return false;
    answered_ = true;
  }
  {
    const std::lock_guard<std::mutex> lock(channel_->mutex);
    channel_->in_flight.erase(id_.dump());
  }
  channel_->send(message);
  return true;
}

bool PendingRequest::respond(json result) { return answer(make_response(id_, std::move(result))); }

bool PendingRequest::fail(ErrorCode code, const std::string& message) {
  return answer(make_error(id_, code, message));
}

bool PendingRequest::answered() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return answered_;
}

bool PendingRequest::cancelled() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return cancelled_;
}

void PendingRequest::on_cancel(std::function<void()> hook) {
  bool now = false;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    now = cancelled_ && !answered_;
    if (!now) cancel_hook_ = hook;
  }
  if (now && hook) hook();
}

void PendingRequest::cancel() {
  std::function<void()> hook;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (answered_ || cancelled_) return;
    cancelled_ = true;
    hook = cancel_hook_;
  }
  if (hook) hook();
}

namespace {

PositionEncoding negotiate(const json& params) {
  const json* offered = nullptr;
  if (params.is_object() && params.contains("capabilities")) {
    const json& caps = params["capabilities"];
    if (caps.is_object() && caps.contains("general") && caps["general"].is_object()) {
      const json& general = caps["general"];
      if (general.contains("positionEncodings")) offered = &general["positionEncodings"];
    }
  }
  if (offered == nullptr || !offered->is_array()) return PositionEncoding::kUtf16;
  for (const json& e : *offered) {
    if (e == "utf-8") return PositionEncoding::kUtf8;
  }
  return PositionEncoding::kUtf16;
}

}  // namespace

const char* encoding_name(PositionEncoding encoding) {
  switch (encoding) {
    case PositionEncoding::kUtf8:
      return "utf-8";
    case PositionEncoding::kUtf16:
      return "utf-16";
    case PositionEncoding::kUtf32:
      return "utf-32";
  }
  return "utf-16";
}

Dispatcher::Dispatcher(Sender send)
    : channel_(std::make_shared<detail::Channel>(std::move(send))) {}

void Dispatcher::send(const json& message) { channel_->send(message); }

void Dispatcher::notify(const std::string& method, json params) {
  send(make_notification(method, std::move(params)));
}

void Dispatcher::notify_serialized(const std::string& method, const std::string& params) {
  channel_->send_text(R"({"jsonrpc":"2.0","method":)" + json(method).dump() + R"(,"params":)" +
                      params + "}");
}

void Dispatcher::request(const std::string& method, json params, ResponseHandler on_response) {
  json id;
  {
    const std::lock_guard<std::mutex> lock(channel_->mutex);
    id = "yagi-lsp/" + std::to_string(channel_->next_request++);
    channel_->awaiting[id.dump()] = std::move(on_response);
  }
  send(json{{"jsonrpc", "2.0"}, {"id", id}, {"method", method}, {"params", std::move(params)}});
}

void Dispatcher::handle_response(const json& value, const Message& message) {
  ResponseHandler handler;
  {
    const std::lock_guard<std::mutex> lock(channel_->mutex);
    const auto it = channel_->awaiting.find(message.id.dump());
    if (it == channel_->awaiting.end()) return;  // not ours, or answered twice
    handler = std::move(it->second);
    channel_->awaiting.erase(it);
  }
  if (!handler) return;
  try {
    handler(value.value("result", json()), value.value("error", json()));
  } catch (const std::exception& e) {
    log_line("response handler failed: " + std::string(e.what()));
  }
}

void Dispatcher::on_deferred_request(const std::string& method, DeferredHandler handler) {
  deferred_[method] = std::move(handler);
}

void Dispatcher::on_request(const std::string& method, RequestHandler handler) {
  requests_[method] = std::move(handler);
}

void Dispatcher::on_notification(const std::string& method, NotificationHandler handler) {
  notifications_[method] = std::move(handler);
}

void Dispatcher::cancel(const json& id) {
  if (!id.is_number_integer() && !id.is_string()) return;
  std::shared_ptr<PendingRequest> running;
  {
    const std::lock_guard<std::mutex> lock(channel_->mutex);
    const auto it = channel_->in_flight.find(id.dump());
    if (it != channel_->in_flight.end()) running = it->second.lock();
  }
  if (running) {
    running->cancel();
    return;
  }
  cancelled_.insert(id.dump());
}

void Dispatcher::handle(const json& value) {
  const Message message = classify(value);
  switch (message.kind) {
    case Message::Kind::kRequest:
      handle_request(message);
      return;
    case Message::Kind::kNotification:
      handle_notification(message);
      return;
    case Message::Kind::kResponse:
      handle_response(value, message);
      return;
    case Message::Kind::kInvalid:
      log_line("invalid message: " + message.error);
      if (!message.id.is_null())
        send(make_error(message.id, ErrorCode::kInvalidRequest, message.error));
      return;
  }
}

json Dispatcher::initialize(const json& params) {
  if (!params.is_object())
    throw RequestError(ErrorCode::kInvalidParams, "params must be an object");
  encoding_ = negotiate(params);
  json capabilities = initialize_ ? initialize_(params, encoding_) : json::object();
  capabilities["positionEncoding"] = encoding_name(encoding_);
  initialized_ = true;
  return json{{"capabilities", std::move(capabilities)},
              {"serverInfo", {{"name", "yagi-lsp"}, {"version", "0.1.0"}}}};
}

void Dispatcher::handle_request(const Message& message) {
  const std::string key = message.id.dump();
  if (cancelled_.erase(key) > 0) {
    send(make_error(message.id, ErrorCode::kRequestCancelled, "request cancelled"));
    return;
  }
  if (shutdown_) {
    send(make_error(message.id, ErrorCode::kInvalidRequest, "the server is shutting down"));
    return;
  }
  try {
    if (message.method == "initialize") {
      if (initialized_) throw RequestError(ErrorCode::kInvalidRequest, "already initialized");
      send(make_response(message.id, initialize(message.params)));
      return;
    }
    if (!initialized_) {
      throw RequestError(ErrorCode::kServerNotInitialized, "the server is not initialized");
    }
    if (message.method == "shutdown") {
      shutdown_ = true;
      timers_ = Timers();
      send(make_response(message.id, nullptr));
      return;
    }
    if (const auto deferred = deferred_.find(message.method); deferred != deferred_.end()) {
      // Registered before the handler runs, so a cancel hook can be reached at once.
      std::shared_ptr<PendingRequest> reply(new PendingRequest(channel_, message.id));
      {
        const std::lock_guard<std::mutex> lock(channel_->mutex);
        channel_->in_flight[key] = reply;
      }
      try {
        deferred->second(message.params, reply);
      } catch (const RequestError& e) {
        reply->fail(e.code(), e.what());
      } catch (const json::exception& e) {
        reply->fail(ErrorCode::kInvalidParams, e.what());
      } catch (const std::exception& e) {
        reply->fail(ErrorCode::kInternalError, e.what());
      }
      return;
    }
    const auto handler = requests_.find(message.method);
    if (handler == requests_.end()) {
      throw RequestError(ErrorCode::kMethodNotFound, "unknown method " + message.method);
    }
    send(make_response(message.id, handler->second(message.params)));
  } catch (const RequestError& e) {
    send(make_error(message.id, e.code(), e.what()));
  } catch (const json::exception& e) {
    send(make_error(message.id, ErrorCode::kInvalidParams, e.what()));
  } catch (const std::exception& e) {
    send(make_error(message.id, ErrorCode::kInternalError, e.what()));
  }
}

void Dispatcher::handle_notification(const Message& message) {
  if (message.method == "exit") {
    exited_ = true;
    return;
  }
  if (message.method == "$/cancelRequest") {
    if (message.params.is_object() && message.params.contains("id")) cancel(message.params["id"]);
    return;
  }
  if (!initialized_ || shutdown_) return;
  const auto handler = notifications_.find(message.method);
  if (handler == notifications_.end()) return;  // unknown notifications are ignored
  try {
    handler->second(message.params);
  } catch (const std::exception& e) {
    log_line(message.method + " failed: " + e.what());
  }
}

}  // namespace yagi::lsp::protocol
