// The ROS plug-in's mapping file (interpreter/plugins/ros/mapping.hpp, docs/ros.md): parsing,
// validation errors that name the key, and reading fields from messages. Needs no ROS.

#include <doctest/doctest.h>

#include <stdexcept>

#include "mapping.hpp"

namespace yagi::ros_plugin {

namespace {

Mapping parse(const std::string& text) { return parse_mapping(text, "m.json"); }

std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const std::runtime_error& error) {
    return error.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("ros mapping: a full mapping parses") {
  const Mapping mapping = parse(R"({
    "node": "patrol", "master_timeout": 1.5, "unmatched": "ignore",
    "signals": [
      {"match": "^goto (\\S+) (\\S+)$",
       "publish": {"topic": "/goal", "type": "geometry_msgs/Pose2D",
                   "fields": {"x": "$1", "y": "$2", "theta": 0}},
       "reply": {"topic": "/arrived", "type": "std_msgs/String", "timeout": 2,
                 "bind": {"$where": "data", "battery": "data.battery"}}},
      {"match": "^dock$", "call": {"service": "/dock", "type": "std_srvs/SetBool",
                                   "fields": {"data": true}, "bind": {"$msg": "message"}}},
      {"match": "^wait$", "sleep": 0.1}
    ],
    "events": [
      {"topic": "/order", "type": "std_msgs/String", "event": "order", "args": {"item": "data"}},
      {"topic": "/bump", "type": "geometry_msgs/Point", "event": "bumped", "args": ["x", "y"]},
      {"topic": "/stop", "type": "std_msgs/Empty", "event": "stop"}
    ]})");
  CHECK(mapping.node == "patrol");
  CHECK(mapping.master_timeout == 1.5);
  CHECK_FALSE(mapping.unmatched_fails);
  REQUIRE(mapping.signals.size() == 3);
  const SignalRule& go = mapping.signals[0];
  REQUIRE(go.publish);
  CHECK(go.publish->type->type == "geometry_msgs/Pose2D");
  CHECK(go.publish->fields == FieldTemplates{{"x", "$1"}, {"y", "$2"}, {"theta", "0"}});
  REQUIRE(go.reply);
  CHECK(go.reply->timeout == 2);
  REQUIRE(go.reply->bind.size() == 2);
  CHECK(go.reply->bind[1].first == "$battery");
  CHECK(go.reply->bind[1].second.field == "data");
  CHECK(go.reply->bind[1].second.json_key == "battery");
  REQUIRE(mapping.signals[1].call);
  CHECK(mapping.signals[1].call->require_success);
  CHECK(mapping.signals[2].sleep == 0.1);
  REQUIRE(mapping.events.size() == 3);
  CHECK_FALSE(mapping.events[0].positional);
  CHECK(mapping.events[0].by_name[0].first == "$item");
  CHECK(mapping.events[1].positional);
  CHECK(mapping.events[1].by_position.size() == 2);
  CHECK(mapping.events[2].positional);
  CHECK(mapping.events[2].by_position.empty());

  std::smatch groups;
  const std::string signal = "goto 1.5 -2";
  const SignalRule* rule = find_rule(mapping, signal, groups);
  REQUIRE(rule == &mapping.signals[0]);
  CHECK(expand_fields(rule->publish->fields, *rule->publish->type, groups) ==
        Fields{{"x", "1.5"}, {"y", "-2"}, {"theta", "0"}});
  const std::string bad = "goto north 2";
  REQUIRE(find_rule(mapping, bad, groups) == &mapping.signals[0]);
  CHECK_THROWS_WITH_AS(expand_fields(rule->publish->fields, *rule->publish->type, groups),
                       "field 'x' of geometry_msgs/Pose2D: 'north' is not a number",
                       std::runtime_error);
  const std::string none = "fly";
  CHECK(find_rule(mapping, none, groups) == nullptr);
}

TEST_CASE("ros mapping: errors name the file and the key") {
  CHECK(error_of("{").starts_with("m.json:1:2: invalid JSON"));
  CHECK(error_of(R"({"signal": []})") ==
        "m.json: unknown key 'signal' (expected events, master_timeout, master_uri, node, "
        "signals, unmatched)");
  CHECK(error_of(R"({"signals": [{"publish": {}}]})") == "m.json: signals[0]: missing key 'match'");
  CHECK(error_of(R"({"signals": [{"match": "("}]})")
            .starts_with("m.json: signals[0].match: bad regular expression '('"));
  CHECK(error_of(R"({"signals": [{"match": "x", "publish": {"topic": "/t"}}]})") ==
        "m.json: signals[0].publish: missing key 'type'");
  CHECK(error_of(R"({"signals": [{"match": "x", "publish": {"topic": "/t", "type": "foo/Bar"}}]})")
            .starts_with("m.json: signals[0].publish.type: unsupported message type 'foo/Bar' "
                         "(supported: std_msgs/String, "));
  CHECK(
      error_of(R"({"signals": [{"match": "x", "publish": {"topic": "/t",
      "type": "std_msgs/String", "fields": {"text": "a"}}}]})") ==
      "m.json: signals[0].publish.fields.text: no field 'text' in std_msgs/String (fields: data)");
  CHECK(error_of(R"({"signals": [{"match": "x", "publish": {"topic": "/t",
      "type": "std_msgs/Int32", "fields": {"data": "$1"}}}]})") ==
        "m.json: signals[0].publish.fields.data: uses $1 but 'x' has 0 capture group(s)");
  CHECK(error_of(R"({"signals": [{"match": "x", "publish": {"topic": "/t",
      "type": "std_msgs/Int32", "fields": {"data": "many"}}}]})") ==
        "m.json: signals[0].publish.fields.data: 'many' is not an integer, but data is an integer");
  CHECK(error_of(R"({"signals": [{"match": "x", "reply": {"topic": "/t",
      "type": "geometry_msgs/Point", "bind": {"$v": "w"}}}]})")
            .starts_with("m.json: signals[0].reply.bind.$v: no field 'w' in geometry_msgs/Point"));
  // FIELD.KEY reads JSON only from string fields.
  CHECK(error_of(R"({"signals": [{"match": "x", "reply": {"topic": "/t",
      "type": "std_msgs/Int32", "bind": {"$v": "data.key"}}}]})")
            .starts_with("m.json: signals[0].reply.bind.$v: no field 'data.key'"));
  CHECK(error_of(R"({"signals": [{"match": "x", "reply": {"topic": "/t",
      "type": "std_msgs/String", "timeout": 0}}]})") ==
        "m.json: signals[0].reply.timeout: must be positive, not 0");
  CHECK(error_of(R"({"signals": [{"match": "x", "call": {"service": "/s",
      "type": "std_srvs/Trigger"}, "publish": {"topic": "/t", "type": "std_msgs/Empty"}}]})") ==
        "m.json: signals[0]: 'call' cannot be combined with 'publish' or 'reply'");
  CHECK(error_of(R"({"signals": [{"match": "x", "call": {"service": "/s",
      "type": "std_srvs/Empty", "require_success": false}}]})") ==
        "m.json: signals[0].call.require_success: the response of std_srvs/Empty has no success");
  CHECK(error_of(R"({"signals": [{"match": "x", "call": {"service": "/s",
      "type": "my_srvs/Go"}}]})")
            .starts_with("m.json: signals[0].call.type: unsupported service type 'my_srvs/Go' "
                         "(supported: std_srvs/Trigger, std_srvs/SetBool, std_srvs/Empty)"));
  CHECK(error_of(R"({"events": [{"topic": "/t", "type": "std_msgs/String"}]})") ==
        "m.json: events[0]: missing key 'event'");
  CHECK(error_of(R"({"events": [{"topic": "/t", "type": "std_msgs/String", "event": "e",
      "args": "data"}]})")
            .starts_with("m.json: events[0].args: must be an object"));
  CHECK(error_of(R"({"unmatched": "skip"})") ==
        "m.json: unmatched: must be \"fail\" or \"ignore\", not 'skip'");
  CHECK_THROWS_WITH_AS(load_mapping("no/such/mapping.json"),
                       "ros: cannot read mapping 'no/such/mapping.json'", std::runtime_error);
}

TEST_CASE("ros mapping: reading fields and JSON keys of a message") {
  const Fields message{{"data", R"({"room": "kitchen", "level": 0.5, "ok": true, "list": [1]})"},
                       {"count", "3"}};
  CHECK(read_field({"count", std::nullopt}, message) == "3");
  CHECK(read_field({"data", "room"}, message) == "kitchen");
  CHECK(read_field({"data", "level"}, message) == "0.5");
  CHECK(read_field({"data", "ok"}, message) == "true");
  CHECK_THROWS_WITH_AS(read_field({"data", "where"}, message), "field 'data' has no key 'where'",
                       std::runtime_error);
  CHECK_THROWS_WITH_AS(read_field({"data", "list"}, message),
                       "key 'list' of field 'data' is an array, expected a string, number or "
                       "boolean",
                       std::runtime_error);
  CHECK_THROWS_WITH_AS(read_field({"count", "x"}, Fields{{"count", "[1"}}),
                       doctest::Contains("field 'count' is not JSON"), std::runtime_error);
  CHECK_THROWS_WITH_AS(read_field({"count", "x"}, Fields{{"count", "7"}}),
                       "field 'count' is not a JSON object but a number", std::runtime_error);
}

}  // namespace yagi::ros_plugin
