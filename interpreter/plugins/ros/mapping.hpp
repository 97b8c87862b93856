#pragma once

// The ROS plug-in's mapping file (docs/ros.md): which signals publish on which topics or call
// which services, where a setting action's external variables come from, and which
// subscribed topics become exogenous events. Parsing validates everything against the
// message catalog up front, so a typo fails at start-up with the file and the JSON path.
// Knows nothing of roscpp.

#include <map>
#include <optional>
#include <regex>
#include <string>
#include <utility>
#include <vector>

#include "message_catalog.hpp"

namespace yagi::ros_plugin {

/// A message as the plug-in sees it: flattened field name → value as a YAGI string.
using Fields = std::map<std::string, std::string>;

/// Where a value read from a message comes from: a field ("data", "linear.x"), or a key of
/// the JSON object held in a string field ("data.battery": the key `battery` of the JSON
/// text in `data`).
struct FieldSource {
  std::string field;
  std::optional<std::string> json_key;
  std::string text() const { return json_key ? field + "." + *json_key : field; }
};

/// Reads `source` from `message`. Throws std::runtime_error ("field 'data' is not a JSON
/// object: …", "field 'data' has no key 'x'", "key 'x' of field 'data' is an array, …").
std::string read_field(const FieldSource& source, const Fields& message);

struct Pattern {
  std::string source;
  std::regex regex;
};

/// Field → value template (`$1` … are the signal's capture groups).
using FieldTemplates = std::vector<std::pair<std::string, std::string>>;
/// External variable (with `$`) → where its value comes from.
using Bindings = std::vector<std::pair<std::string, FieldSource>>;

struct PublishRule {
  std::string topic;
  const MessageInfo* type = nullptr;
  FieldTemplates fields;              // fields not given keep their zero value
  double wait_for_subscribers = 1.0;  // seconds to wait for a first subscriber, then publish
};

struct ReplyRule {
  std::string topic;
  const MessageInfo* type = nullptr;
  double timeout = 5.0;  // seconds
  Bindings bind;
};

struct CallRule {
  std::string service;
  const ServiceInfo* type = nullptr;
  FieldTemplates fields;        // of the request
  double timeout = 5.0;         // seconds
  Bindings bind;                // from the response
  bool require_success = true;  // a response with success == false fails the action
};

struct SignalRule {
  std::string where;  // "signals[2]", for messages
  Pattern match;
  std::optional<PublishRule> publish;
  std::optional<ReplyRule> reply;
  std::optional<CallRule> call;
  double sleep = 0;  // seconds to wait before answering
};

struct EventRule {
  std::string where;  // "events[0]"
  std::string topic;
  const MessageInfo* type = nullptr;
  std::string event;
  bool positional = false;
  std::vector<std::pair<std::string, FieldSource>> by_name;  // parameter (with `$`) → source
  std::vector<FieldSource> by_position;
};

struct Mapping {
  std::string node = "yagi";
  std::optional<std::string> master_uri;  // absent: ROS_MASTER_URI
  double master_timeout = 3.0;            // seconds
  bool unmatched_fails = true;            // "unmatched": "fail" (default) or "ignore"
  std::vector<SignalRule> signals;
  std::vector<EventRule> events;
};

/// Parses and validates a mapping; `origin` (the file name) starts every error message.
/// Throws std::runtime_error.
Mapping parse_mapping(const std::string& text, const std::string& origin);
Mapping load_mapping(const std::string& path);

/// The first rule whose `match` finds the signal (std::regex_search), or nullptr.
const SignalRule* find_rule(const Mapping& mapping, const std::string& signal, std::smatch& groups);

/// The message fields of `templates`, expanded with the signal's groups and checked against
/// their kinds. Throws std::runtime_error naming the field ("field 'x' of
/// geometry_msgs/Pose2D: 'a' is not a number").
Fields expand_fields(const FieldTemplates& templates, const MessageInfo& type,
                     const std::smatch& groups);

}  // namespace yagi::ros_plugin
