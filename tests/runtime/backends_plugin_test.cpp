#include <dlfcn.h>
#include <doctest/doctest.h>
#include <sqlite3.h>

#include <cstdlib>
#include <stdexcept>

#include "yagi/runtime/system_interface.hpp"

namespace yagi::runtime {

namespace {

SignalRequest signal(std::string text, std::vector<std::string> externals = {}) {
  SignalRequest request;
  request.action = "act";
  request.signal = std::move(text);
  request.externals = std::move(externals);
  return request;
}

const std::string kPlugin = YAGI_EXAMPLE_PLUGIN;

}  // namespace

TEST_CASE("plugin: the example plug-in answers externals with 'ok' by default") {
  const auto robot = make_system_interface("plugin:" + kPlugin);
  const SignalResult result = robot->execute(signal("read", {"$color", "$state"}));
  CHECK(result.ok);
  CHECK(result.bindings == std::map<std::string, std::string>{{"$color", "ok"}, {"$state", "ok"}});
  CHECK(robot->poll_events(1).empty());
}

TEST_CASE("plugin: the example plug-in's CONFIG sets answers and an event") {
  // Everything after the path's colon is CONFIG, colons included.
  const auto robot = make_system_interface(
      "plugin:" + kPlugin + ":$color=green,default=none,event_on=goto M1,event=arrived," +
      "event_args=M1|a:b");
  const SignalResult result = robot->execute(signal("read", {"$color", "$state"}));
  CHECK(result.bindings ==
        std::map<std::string, std::string>{{"$color", "green"}, {"$state", "none"}});
  CHECK(robot->execute(signal("goto M2")).ok);
  CHECK(robot->poll_events(1).empty());
  CHECK(robot->execute(signal("goto M1")).ok);
  const std::vector<ExogenousEvent> events = robot->poll_events(2);
  REQUIRE(events.size() == 1);
  CHECK(events[0].name == "arrived");
  CHECK(events[0].positional);
  CHECK(events[0].by_position == std::vector<std::string>{"M1", "a:b"});
}

TEST_CASE("plugin: loading errors are clear") {
  CHECK_THROWS_WITH_AS(make_system_interface("plugin:/nonexistent/robot.so"),
                       doctest::Contains("plugin: cannot load '/nonexistent/robot.so'"),
                       std::runtime_error);
  CHECK_THROWS_WITH_AS(make_system_interface("plugin:robot-in-cwd.so"),
                       doctest::Contains("cannot load 'robot-in-cwd.so': ./robot-in-cwd.so"),
                       std::runtime_error);
  // A real shared library without the factory: the SQLite library the tests link.
  Dl_info info{};
  REQUIRE(dladdr(reinterpret_cast<void*>(&sqlite3_libversion), &info) != 0);
  CHECK_THROWS_WITH_AS(make_system_interface(std::string("plugin:") + info.dli_fname),
                       doctest::Contains("does not export yagi_create_system_interface"),
                       std::runtime_error);
  CHECK_THROWS_WITH_AS(make_system_interface("plugin:" + kPlugin + ":bogus=1"),
                       doctest::Contains("failed to start: example plugin: unknown key 'bogus'"),
                       std::runtime_error);
}

TEST_CASE("backend factory: ros:MAPPING loads the bundled plug-in, or says where it looked") {
  // This test binary has no ROS plug-in beside it.
  unsetenv("YAGI_ROS_PLUGIN");
  CHECK_THROWS_WITH_AS(make_system_interface("ros:robot.ros.json"),
                       doctest::Contains("ros: cannot find libyagi_ros_plugin.so (looked in "),
                       std::runtime_error);
  // YAGI_ROS_PLUGIN names the library; the mapping is its CONFIG, and a start-up error is
  // reported as the plug-in's own ("ros: WHY"), without the library's path.
  setenv("YAGI_ROS_PLUGIN", kPlugin.c_str(), 1);
  CHECK_THROWS_WITH_AS(make_system_interface("ros:robot.ros.json"),
                       "ros: example plugin: expected key=value: robot.ros.json",
                       std::runtime_error);
  CHECK(make_system_interface("ros:$v=1") != nullptr);
  unsetenv("YAGI_ROS_PLUGIN");
}

TEST_CASE("backend factory: unknown and malformed specifications") {
  CHECK_THROWS_WITH_AS(make_system_interface("ros2:/robot"),
                       "unknown backend 'ros2'; expected console, sim:FILE, process:COMMAND, "
                       "plugin:PATH or ros:MAPPING",
                       std::runtime_error);
  CHECK_THROWS_WITH_AS(
      make_system_interface(""),
      "unknown backend ''; expected console, sim:FILE, process:COMMAND, plugin:PATH or ros:MAPPING",
      std::runtime_error);
  for (const char* spec : {"sim", "sim:", "plugin", "plugin:", "console:x", "ros", "ros:"}) {
    CAPTURE(spec);
    CHECK_THROWS_WITH_AS(make_system_interface(spec), doctest::Contains("malformed backend"),
                         std::runtime_error);
  }
  CHECK_THROWS_AS(make_system_interface("process"), std::runtime_error);
  CHECK(make_system_interface("console") != nullptr);
}

}  // namespace yagi::runtime
