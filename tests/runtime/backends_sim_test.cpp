#include <doctest/doctest.h>

#include <stdexcept>

#include "backends_test_support.hpp"
#include "runtime/backends/sim_backend.hpp"

namespace yagi::runtime {

namespace {

backends::SimSystemInterface sim(const std::string& json) {
  return backends::SimSystemInterface(backends::parse_sim_script(json, "test.sim.json"));
}

SignalRequest signal(std::string text, std::vector<std::string> externals = {}) {
  SignalRequest request;
  request.action = "act";
  request.signal = std::move(text);
  request.externals = std::move(externals);
  return request;
}

std::vector<std::string> names(const std::vector<ExogenousEvent>& events) {
  std::vector<std::string> result;
  for (const ExogenousEvent& event : events) result.push_back(event.name);
  return result;
}

std::string load_error(const std::string& json) {
  try {
    backends::parse_sim_script(json, "bad.sim.json");
  } catch (const std::runtime_error& error) {
    return error.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("backend sim: the c09 conformance script delivers its events in order") {
  // A copy of shared/conformance/c09_events.sim.json.
  auto robot = sim(R"({"answers": [],
 "events": [{"after_step": 1, "name": "announce", "args": {"$m": "M1"}},
            {"after_step": 2, "name": "start", "args": {}}]})");
  CHECK(robot.poll_events(0).empty());
  const auto first = robot.poll_events(1);
  REQUIRE(first.size() == 1);
  CHECK(first[0].name == "announce");
  CHECK_FALSE(first[0].positional);
  CHECK(first[0].by_name == std::vector<std::pair<std::string, std::string>>{{"$m", "M1"}});
  CHECK(robot.execute(signal("sleep")).ok);
  const auto second = robot.poll_events(2);
  REQUIRE(second.size() == 1);
  CHECK(second[0].name == "start");
  CHECK(second[0].by_name.empty());
  CHECK(robot.poll_events(3).empty());
  CHECK(robot.signals() == std::vector<std::string>{"sleep"});
}

TEST_CASE("backend sim: the shared conformance file c09_events.sim.json loads") {
  // The conformance suite lives beside the repository (shared/conformance); skip without it.
  const std::string path =
      std::string(YAGI_SOURCE_DIR) + "/../shared/conformance/c09_events.sim.json";
  if (!std::filesystem::exists(path)) return;
  const backends::SimScript script = backends::load_sim_script(path);
  CHECK(script.answers.empty());
  REQUIRE(script.events.size() == 2);
  CHECK(script.events[0].after_step == 1u);
  CHECK(script.events[0].event.name == "announce");
  CHECK(script.events[1].after_step == 2u);
  CHECK(script.events[1].event.name == "start");
}

TEST_CASE("backend sim: after_step events come at the first poll at or after their step") {
  auto robot = sim(R"({"events": [{"after_step": 5, "name": "late"},
                                   {"after_step": 2, "name": "early"},
                                   {"after_step": 3, "name": "middle"}]})");
  CHECK(robot.poll_events(1).empty());
  CHECK(names(robot.poll_events(4)) == std::vector<std::string>{"early", "middle"});
  CHECK(names(robot.poll_events(9)) == std::vector<std::string>{"late"});
  CHECK(robot.poll_events(10).empty());
}

TEST_CASE("backend sim: the first matching answer binds, with capture groups") {
  auto robot = sim(R"({"answers": [
      {"match": "^read (\\w+) at (\\w+)$", "bind": {"$what": "$1", "$where": "$2", "$all": "$0",
                                                   "$cost": "$$5 $status"}},
      {"match": "read", "bind": {"$what": "fallback"}}]})");
  const SignalResult result = robot.execute(signal("read light at M1", {"$what", "$where"}));
  CHECK(result.ok);
  CHECK(result.bindings.at("$what") == "light");
  CHECK(result.bindings.at("$where") == "M1");
  CHECK(result.bindings.at("$all") == "read light at M1");
  CHECK(result.bindings.at("$cost") == "$5 $status");
  // regex_search: the pattern may match anywhere in the signal.
  CHECK(robot.execute(signal("please read it", {"$what"})).bindings.at("$what") == "fallback");
}

TEST_CASE("backend sim: times, error answers and signals without answers") {
  auto robot = sim(R"({"answers": [
      {"match": "^sense$", "times": 2, "bind": {"$v": "first"}},
      {"match": "^sense$", "times": 1, "error": "sensor offline"},
      {"match": "^grab$", "error": "gripper jammed"}]})");
  CHECK(robot.execute(signal("sense", {"$v"})).bindings.at("$v") == "first");
  CHECK(robot.execute(signal("sense", {"$v"})).bindings.at("$v") == "first");
  const SignalResult offline = robot.execute(signal("sense", {"$v"}));
  CHECK_FALSE(offline.ok);
  CHECK(offline.error == "sensor offline");
  const SignalResult exhausted = robot.execute(signal("sense", {"$v"}));
  CHECK_FALSE(exhausted.ok);
  CHECK(exhausted.error == "sim: no answer matches signal 'sense'");
  // An error answer fails an ordinary action too; an unmatched ordinary action just happens.
  CHECK_FALSE(robot.execute(signal("grab")).ok);
  CHECK(robot.execute(signal("wave")).ok);
  CHECK(robot.signals() ==
        std::vector<std::string>{"sense", "sense", "sense", "sense", "grab", "wave"});
}

TEST_CASE("backend sim: on_signal events are queued for the next poll") {
  auto robot = sim(R"({"events": [
      {"after_step": 1, "name": "tick"},
      {"on_signal": "^goto (\\w+)$", "name": "arrived", "args": ["$1", "fixed"]},
      {"on_signal": "goto", "times": 1, "name": "once", "args": {"place": "$0"}}]})");
  CHECK(robot.execute(signal("goto M1")).ok);
  CHECK(robot.execute(signal("goto M2")).ok);
  const auto events = robot.poll_events(1);
  CHECK(names(events) == std::vector<std::string>{"arrived", "once", "arrived", "tick"});
  CHECK(events[0].positional);
  CHECK(events[0].by_position == std::vector<std::string>{"M1", "fixed"});
  CHECK(events[1].by_name == std::vector<std::pair<std::string, std::string>>{{"$place", "goto"}});
  CHECK(events[2].by_position == std::vector<std::string>{"M2", "fixed"});
  CHECK(robot.poll_events(2).empty());
}

TEST_CASE("backend sim: bad scripts fail at load with the file and where") {
  CHECK(load_error("{\"answers\": [\n  {\"match\": \"x\",}\n]}") ==
        "bad.sim.json:2:17: invalid JSON: syntax error while parsing object key - unexpected '}'; "
        "expected string literal");
  CHECK(load_error("[]") == "bad.sim.json: must be an object, not an array");
  CHECK(load_error(R"({"answer": []})") ==
        "bad.sim.json: unknown key 'answer' (expected answers, events)");
  CHECK(load_error(R"({"answers": {}})") ==
        "bad.sim.json: answers: must be an array, not an object");
  CHECK(load_error(R"({"answers": [{"match": "("}]})")
            .starts_with("bad.sim.json: answers[0].match: bad regular expression '(': "));
  CHECK(load_error(R"({"answers": [{"bind": {}}]})") ==
        "bad.sim.json: answers[0]: missing key 'match'");
  CHECK(load_error(R"({"answers": [{"match": "x", "bind": {"$v": 3}}]})") ==
        "bad.sim.json: answers[0].bind.$v: must be a string, not a number");
  CHECK(load_error(R"({"answers": [{"match": "x", "bind": {"v": "a"}}]})") ==
        "bad.sim.json: answers[0].bind.v: variable names start with '$'");
  CHECK(load_error(R"js({"answers": [{"match": "(x)", "bind": {"$v": "$2"}}]})js") ==
        "bad.sim.json: answers[0].bind.$v: uses $2 but '(x)' has 1 capture group(s)");
  CHECK(load_error(R"({"answers": [{"match": "x", "times": -1}]})") ==
        "bad.sim.json: answers[0].times: must be a non-negative integer, not -1");
  CHECK(load_error(R"({"events": [{"name": "e"}]})") ==
        "bad.sim.json: events[0]: needs exactly one of 'after_step' and 'on_signal'");
  CHECK(load_error(R"({"events": [{"after_step": "3", "name": "e"}]})") ==
        "bad.sim.json: events[0].after_step: must be a non-negative integer, not a string");
  CHECK(load_error(R"({"events": [{"after_step": 3}]})") ==
        "bad.sim.json: events[0]: missing key 'name'");
  CHECK(load_error(R"({"events": [{"after_step": 3, "name": "e", "args": [1]}]})") ==
        "bad.sim.json: events[0]: event e argument #1 must be a string, not a number");
  CHECK(load_error(R"({"events": [{"after_step": 3, "name": "e", "args": "x"}]})") ==
        "bad.sim.json: events[0]: event e args must be an object or an array, not a string");
}

TEST_CASE("backend sim: created from a file by make_system_interface") {
  const test::ScratchDir dir;
  const std::string path = dir.write(
      "robot.sim.json", R"({"answers": [{"match": "^read$", "bind": {"$color": "green"}}]})");
  const auto robot = make_system_interface("sim:" + path);
  SignalRequest request = signal("read", {"$color"});
  CHECK(robot->execute(request).bindings.at("$color") == "green");
  CHECK_THROWS_WITH_AS(make_system_interface("sim:" + dir.file("missing.json")),
                       doctest::Contains("sim: cannot read"), std::runtime_error);
  const std::string bad = dir.write("bad.json", "{\n  \"answers\": [\n");
  CHECK_THROWS_WITH_AS(make_system_interface("sim:" + bad),
                       doctest::Contains((bad + ":3:1: invalid JSON").c_str()), std::runtime_error);
}

}  // namespace yagi::runtime
