#pragma once

// The JSON-lines protocol of `--backend process:COMMAND` (docs/system-interface.md): one
// request line per signal to the robot, reply and event lines back.

#include <cstdint>
#include <string>

#include "yagi/runtime/system_interface.hpp"

namespace yagi::runtime::backends {

/// {"type":"signal","id":…,"step":…,"action":…,"args":[…],"signal":…,"externals":[…]} and a
/// newline.
std::string encode_request(uint64_t id, const SignalRequest& request);

/// One line from the robot, decoded.
struct RobotMessage {
  enum class Kind { kReply, kEvent, kBad };
  Kind kind = Kind::kBad;
  uint64_t id = 0;       // kReply
  SignalResult result;   // kReply
  ExogenousEvent event;  // kEvent
  std::string problem;   // kBad: what is wrong with the line
};

RobotMessage decode_message(const std::string& line);

}  // namespace yagi::runtime::backends
