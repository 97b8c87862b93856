#include "protocol/jsonrpc.hpp"

namespace yagi::lsp::protocol {

Message classify(const json& value) {
  Message m;
  if (!value.is_object()) {
    m.error = "a message must be a JSON object";
    return m;
  }
  const auto id = value.find("id");
  if (id != value.end() && (id->is_number_integer() || id->is_string())) m.id = *id;
  if (value.value("jsonrpc", json()) != "2.0") {
    m.error = "\"jsonrpc\" must be \"2.0\"";
    return m;
  }
  if (id != value.end() && !id->is_number_integer() && !id->is_string() && !id->is_null()) {
    m.error = "\"id\" must be an integer or a string";
    return m;
  }
  const auto method = value.find("method");
  if (method == value.end()) {
    if (id == value.end()) {
      m.error = "neither \"method\" nor \"id\"";
      return m;
    }
    m.kind = Message::Kind::kResponse;
    m.id = *id;
    return m;
  }
  if (!method->is_string()) {
    m.error = "\"method\" must be a string";
    return m;
  }
  m.method = method->get<std::string>();
  m.params = value.value("params", json());
  if (id == value.end()) {
    m.kind = Message::Kind::kNotification;
  } else {
    m.kind = Message::Kind::kRequest;
    m.id = *id;
  }
  return m;
}

json make_response(const json& id, json result) {
  return json{{"jsonrpc", "2.0"}, {"id", id}, {"result", std::move(result)}};
}

json make_error(const json& id, ErrorCode code, const std::string& message) {
  return json{{"jsonrpc", "2.0"},
              {"id", id},
              {"error", {{"code", static_cast<int>(code)}, {"message", message}}}};
}

json make_notification(const std::string& method, json params) {
  return json{{"jsonrpc", "2.0"}, {"method", method}, {"params", std::move(params)}};
}

}  // namespace yagi::lsp::protocol
