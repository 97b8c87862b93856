#include "protocol/dispatcher.hpp"

#include "protocol/log.hpp"

namespace yagi::lsp::protocol {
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

void Dispatcher::on_request(const std::string& method, RequestHandler handler) {
  requests_[method] = std::move(handler);
}

void Dispatcher::on_notification(const std::string& method, NotificationHandler handler) {
  notifications_[method] = std::move(handler);
}

void Dispatcher::cancel(const json& id) {
  if (id.is_number_integer() || id.is_string()) cancelled_.insert(id.dump());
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
      return;  // the server sends no requests yet, so no response is awaited
    case Message::Kind::kInvalid:
      log_line("invalid message: " + message.error);
      if (!message.id.is_null())
        send_(make_error(message.id, ErrorCode::kInvalidRequest, message.error));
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
    send_(make_error(message.id, ErrorCode::kRequestCancelled, "request cancelled"));
    return;
  }
  if (shutdown_) {
    send_(make_error(message.id, ErrorCode::kInvalidRequest, "the server is shutting down"));
    return;
  }
  try {
    if (message.method == "initialize") {
      if (initialized_) throw RequestError(ErrorCode::kInvalidRequest, "already initialized");
      send_(make_response(message.id, initialize(message.params)));
      return;
    }
    if (!initialized_) {
      throw RequestError(ErrorCode::kServerNotInitialized, "the server is not initialized");
    }
    if (message.method == "shutdown") {
      shutdown_ = true;
      timers_ = Timers();
      send_(make_response(message.id, nullptr));
      return;
    }
    const auto handler = requests_.find(message.method);
    if (handler == requests_.end()) {
      throw RequestError(ErrorCode::kMethodNotFound, "unknown method " + message.method);
    }
    send_(make_response(message.id, handler->second(message.params)));
  } catch (const RequestError& e) {
    send_(make_error(message.id, e.code(), e.what()));
  } catch (const json::exception& e) {
    send_(make_error(message.id, ErrorCode::kInvalidParams, e.what()));
  } catch (const std::exception& e) {
    send_(make_error(message.id, ErrorCode::kInternalError, e.what()));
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
