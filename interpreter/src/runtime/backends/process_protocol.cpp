#include "process_protocol.hpp"

#include <stdexcept>

#include "json_support.hpp"

namespace yagi::runtime::backends {

std::string encode_request(uint64_t id, const SignalRequest& request) {
  const Json line = {{"type", "signal"},
                     {"id", id},
                     {"step", request.step},
                     {"action", request.action},
                     {"args", request.arguments},
                     {"signal", request.signal},
                     {"externals", request.externals}};
  // `replace`: a value that is not valid UTF-8 must not make dump() throw mid-run.
  return line.dump(-1, ' ', false, Json::error_handler_t::replace) + "\n";
}

namespace {

RobotMessage bad(std::string problem) {
  RobotMessage message;
  message.problem = std::move(problem);
  return message;
}

RobotMessage decode_reply(const Json& json) {
  if (!json.contains("id") || !json["id"].is_number_unsigned()) {
    return bad("a reply needs a non-negative integer \"id\"");
  }
  RobotMessage message;
  message.kind = RobotMessage::Kind::kReply;
  message.id = json["id"].get<uint64_t>();
  if (json.contains("error")) {
    if (!json["error"].is_string()) return bad("\"error\" must be a string");
    message.result = SignalResult{false, json["error"].get<std::string>(), {}};
    return message;
  }
  if (!json.contains("bindings")) return message;
  const Json& bindings = json["bindings"];
  if (!bindings.is_object()) return bad("\"bindings\" must be an object");
  for (const auto& [variable, value] : bindings.items()) {
    if (!value.is_string()) {
      return bad("binding " + variable + " must be a string, not " + describe_type(value));
    }
    message.result.bindings[variable.starts_with('$') ? variable : "$" + variable] =
        value.get<std::string>();
  }
  return message;
}

RobotMessage decode_event(const Json& json) {
  if (!json.contains("name") || !json["name"].is_string()) {
    return bad("an event needs a string \"name\"");
  }
  RobotMessage message;
  message.kind = RobotMessage::Kind::kEvent;
  try {
    message.event = make_event(json["name"].get<std::string>(),
                               json.contains("args") ? json["args"] : Json(), "event");
  } catch (const std::runtime_error& error) {
    return bad(error.what());
  }
  return message;
}

}  // namespace

RobotMessage decode_message(const std::string& line) {
  Json json;
  try {
    json = Json::parse(line);
  } catch (const Json::parse_error& error) {
    return bad("invalid JSON at byte " + std::to_string(error.byte) + ": " +
               parse_error_text(error));
  }
  if (!json.is_object() || !json.contains("type") || !json["type"].is_string()) {
    return bad("expected an object with a string \"type\"");
  }
  const std::string type = json["type"].get<std::string>();
  if (type == "reply") return decode_reply(json);
  if (type == "event") return decode_event(json);
  return bad("unknown type \"" + type + "\" (expected \"reply\" or \"event\")");
}

}  // namespace yagi::runtime::backends
