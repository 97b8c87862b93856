#include "message_catalog.hpp"

#include <charconv>
#include <cstdint>

namespace yagi::ros_plugin {

namespace {

constexpr FieldKind S = FieldKind::kString;
constexpr FieldKind B = FieldKind::kBool;
constexpr FieldKind I = FieldKind::kInt;
constexpr FieldKind F = FieldKind::kFloat;

std::vector<FieldInfo> vector3(const std::string& prefix) {
  return {{prefix + "x", F}, {prefix + "y", F}, {prefix + "z", F}};
}

std::vector<FieldInfo> join(std::vector<FieldInfo> a, const std::vector<FieldInfo>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

const std::vector<MessageInfo>& messages() {
  static const std::vector<MessageInfo> list = {
      {"std_msgs/String", {{"data", S}}},
      {"std_msgs/Bool", {{"data", B}}},
      {"std_msgs/Int32", {{"data", I}}},
      {"std_msgs/Int64", {{"data", I}}},
      {"std_msgs/Float32", {{"data", F}}},
      {"std_msgs/Float64", {{"data", F}}},
      {"std_msgs/Empty", {}},
      {"geometry_msgs/Point", vector3("")},
      {"geometry_msgs/Vector3", vector3("")},
      {"geometry_msgs/Pose2D", {{"x", F}, {"y", F}, {"theta", F}}},
      {"geometry_msgs/Twist", join(vector3("linear."), vector3("angular."))},
      {"geometry_msgs/Pose",
       join(vector3("position."), join(vector3("orientation."), {{"orientation.w", F}}))},
  };
  return list;
}

const std::vector<ServiceInfo>& services() {
  static const std::vector<ServiceInfo> list = {
      {"std_srvs/Trigger",
       {"std_srvs/TriggerRequest", {}},
       {"std_srvs/TriggerResponse", {{"success", B}, {"message", S}}}},
      {"std_srvs/SetBool",
       {"std_srvs/SetBoolRequest", {{"data", B}}},
       {"std_srvs/SetBoolResponse", {{"success", B}, {"message", S}}}},
      {"std_srvs/Empty", {"std_srvs/EmptyRequest", {}}, {"std_srvs/EmptyResponse", {}}},
  };
  return list;
}

template <class T>
std::string names(const std::vector<T>& list) {
  std::string out;
  for (const T& item : list) out += (out.empty() ? "" : ", ") + item.type;
  return out;
}

}  // namespace

const FieldInfo* MessageInfo::field(const std::string& name) const {
  for (const FieldInfo& info : fields) {
    if (info.name == name) return &info;
  }
  return nullptr;
}

std::string MessageInfo::field_list() const {
  std::string out;
  for (const FieldInfo& info : fields) out += (out.empty() ? "" : ", ") + info.name;
  return out.empty() ? "(none)" : out;
}

const MessageInfo* find_message(const std::string& type) {
  for (const MessageInfo& info : messages()) {
    if (info.type == type) return &info;
  }
  return nullptr;
}

const ServiceInfo* find_service(const std::string& type) {
  for (const ServiceInfo& info : services()) {
    if (info.type == type) return &info;
  }
  return nullptr;
}

std::string message_type_list() { return names(messages()); }
std::string service_type_list() { return names(services()); }

const char* kind_name(FieldKind kind) {
  switch (kind) {
    case FieldKind::kString:
      return "a string";
    case FieldKind::kBool:
      return "a boolean";
    case FieldKind::kInt:
      return "an integer";
    case FieldKind::kFloat:
      return "a number";
  }
  return "a value";
}

bool check_value(FieldKind kind, const std::string& text, std::string& reason) {
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  switch (kind) {
    case FieldKind::kString:
      return true;
    case FieldKind::kBool:
      if (text == "true" || text == "false" || text == "1" || text == "0") return true;
      reason = "'" + text + "' is not a boolean (true, false, 1 or 0)";
      return false;
    case FieldKind::kInt: {
      int64_t value = 0;
      const auto [next, error] = std::from_chars(begin, end, value);
      if (error == std::errc() && next == end && !text.empty()) return true;
      reason = error == std::errc::result_out_of_range ? "'" + text + "' is out of range"
                                                       : "'" + text + "' is not an integer";
      return false;
    }
    case FieldKind::kFloat: {
      double value = 0;
      const auto [next, error] = std::from_chars(begin, end, value);
      if (error == std::errc() && next == end && !text.empty()) return true;
      reason = "'" + text + "' is not a number";
      return false;
    }
  }
  return false;
}

}  // namespace yagi::ros_plugin
