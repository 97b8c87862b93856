#pragma once

// The ROS message and service types the ROS plug-in supports (docs/ros.md), as data: their
// names and flattened fields. Knows nothing of roscpp, so a mapping file is validated (and
// tested) on machines without ROS; ros_plugin.cpp binds each entry to its roscpp type.

#include <string>
#include <vector>

namespace yagi::ros_plugin {

/// How a field's value is written as a YAGI string: text as is, `true`/`false`, a decimal
/// integer, a floating-point number (shortest round-trip form).
enum class FieldKind { kString, kBool, kInt, kFloat };

struct FieldInfo {
  std::string name;  // flattened: "x", "linear.x", "position.z"
  FieldKind kind;
};

struct MessageInfo {
  std::string type;  // "std_msgs/String"
  std::vector<FieldInfo> fields;

  const FieldInfo* field(const std::string& name) const;
  std::string field_list() const;  // "x, y, theta", or "(none)"
};

struct ServiceInfo {
  std::string type;  // "std_srvs/SetBool"
  MessageInfo request;
  MessageInfo response;
};

const MessageInfo* find_message(const std::string& type);
const ServiceInfo* find_service(const std::string& type);
std::string message_type_list();  // "std_msgs/String, std_msgs/Bool, ..."
std::string service_type_list();

const char* kind_name(FieldKind kind);  // "a string", "a boolean", ...

/// Whether `text` is a valid value of `kind` (for kString always); on failure the reason,
/// e.g. "'fast' is not a number". Booleans are true/false/1/0; integers are decimal and fit
/// 64 bits (ros_plugin.cpp range-checks narrower fields); floats are decimal or `inf`/`nan`.
bool check_value(FieldKind kind, const std::string& text, std::string& reason);

}  // namespace yagi::ros_plugin
