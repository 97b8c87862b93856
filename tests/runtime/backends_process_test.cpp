#include <doctest/doctest.h>
#include <signal.h>
#include <sys/wait.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "backends_test_support.hpp"
#include "runtime/backends/process_backend.hpp"

namespace yagi::runtime {

namespace {

using namespace std::chrono_literals;

backends::ProcessOptions robot(const std::string& script, std::chrono::milliseconds timeout = 10s) {
  backends::ProcessOptions options;
  const bool python = script.ends_with(".py");
  options.command = (python ? "python3 " : "sh ") + test::test_data(script);
  options.timeout = timeout;
  options.grace = 1s;
  return options;
}

SignalRequest signal(std::string text, std::vector<std::string> externals = {},
                     std::vector<std::string> arguments = {}) {
  SignalRequest request;
  request.step = 4;
  request.action = "act";
  request.arguments = std::move(arguments);
  request.signal = std::move(text);
  request.externals = std::move(externals);
  return request;
}

/// Polls until at least `count` events have arrived (the robot runs concurrently).
std::vector<ExogenousEvent> wait_for_events(SystemInterface& backend, size_t count) {
  std::vector<ExogenousEvent> events;
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  while (events.size() < count && std::chrono::steady_clock::now() < deadline) {
    for (ExogenousEvent& event : backend.poll_events(0)) events.push_back(std::move(event));
    std::this_thread::sleep_for(10ms);
  }
  return events;
}

/// Running (or stopped), as opposed to gone or a zombie.
bool alive(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(stat, line)) return false;
  const size_t paren = line.rfind(')');  // the state follows the parenthesized command name
  return paren != std::string::npos && paren + 2 < line.size() && line[paren + 2] != 'Z';
}

/// True when this process has no child left, running or zombie.
bool no_children() { return ::waitpid(-1, nullptr, WNOHANG) == -1 && errno == ECHILD; }

}  // namespace

TEST_CASE("backend process: a robot answers signals over JSON lines") {
  {
    backends::ProcessSystemInterface backend(robot("echo_robot.py"));
    const SignalResult read = backend.execute(signal("read", {"$color", "$state"}));
    CHECK(read.ok);
    CHECK(read.bindings ==
          std::map<std::string, std::string>{{"$color", "read/$color"}, {"$state", "read/$state"}});
    CHECK(backend.execute(signal("goto M1")).ok);

    const SignalResult failed = backend.execute(signal("fail"));
    CHECK_FALSE(failed.ok);
    CHECK(failed.error == "gripper jammed");

    // The request as the robot received it: the documented schema, hostile text intact.
    const SignalResult echo =
        backend.execute(signal("echo", {"$request"}, {"it's", "\"quoted\"", "Grüße"}));
    REQUIRE(echo.ok);
    const auto sent = nlohmann::json::parse(echo.bindings.at("$request"));
    CHECK(sent == nlohmann::json{{"type", "signal"},
                                 {"id", 4},
                                 {"step", 4},
                                 {"action", "act"},
                                 {"args", {"it's", "\"quoted\"", "Grüße"}},
                                 {"signal", "echo"},
                                 {"externals", {"$request"}}});
  }
  CHECK(no_children());
}

TEST_CASE("backend process: events arrive before, between and with replies") {
  backends::ProcessSystemInterface backend(robot("event_robot.py"));
  const std::vector<ExogenousEvent> startup = wait_for_events(backend, 2);
  REQUIRE(startup.size() == 2);
  CHECK(startup[0].name == "game_state");
  CHECK_FALSE(startup[0].positional);
  CHECK(startup[0].by_name ==
        std::vector<std::pair<std::string, std::string>>{{"$phase", "PRODUCTION"}});
  CHECK(startup[1].name == "machine");
  CHECK(startup[1].positional);
  CHECK(startup[1].by_position == std::vector<std::string>{"M1", "idle"});

  CHECK(backend.execute(signal("goto M1")).ok);
  CHECK(backend.execute(signal("goto M2")).ok);
  // The ack events came before their replies, so execute() already queued them.
  const std::vector<ExogenousEvent> acks = backend.poll_events(5);
  REQUIRE(acks.size() == 2);
  CHECK(acks[0].by_position == std::vector<std::string>{"goto M1"});
  CHECK(acks[1].by_position == std::vector<std::string>{"goto M2"});
  CHECK(backend.poll_events(6).empty());
}

TEST_CASE("backend process: a robot that exits fails the action, without SIGPIPE") {
  backends::ProcessSystemInterface backend(robot("dying_robot.sh"));
  const SignalResult first = backend.execute(signal("goto M1"));
  CHECK_FALSE(first.ok);
  CHECK(first.error.find("exited (exit status 3) before replying to signal #1 ('goto M1')") !=
        std::string::npos);
  // The pipe is closed now: writing must not kill the test with SIGPIPE.
  const SignalResult second = backend.execute(signal("goto M2"));
  CHECK_FALSE(second.ok);
  CHECK(second.error.find("exited (exit status 3) before signal #2") != std::string::npos);
  CHECK(backend.poll_events(2).empty());
}

TEST_CASE("backend process: writing to a robot that is already gone") {
  backends::ProcessOptions options;
  options.command = "exit 0";
  backends::ProcessSystemInterface backend(options);
  std::this_thread::sleep_for(100ms);
  for (int i = 0; i < 3; ++i) {
    const SignalResult result = backend.execute(signal(std::string(100000, 'x')));
    CHECK_FALSE(result.ok);
    CHECK(result.error.find("exited (exit status 0)") != std::string::npos);
  }
}

TEST_CASE("backend process: a command that does not exist") {
  backends::ProcessOptions options;
  options.command = "/nonexistent/robot --fast 2>/dev/null";
  backends::ProcessSystemInterface backend(options);
  const SignalResult result = backend.execute(signal("goto"));
  CHECK_FALSE(result.ok);
  CHECK(result.error.find("exit status 127") != std::string::npos);
}

TEST_CASE("backend process: garbage lines fail the action with the line") {
  std::ostringstream warnings;
  backends::ProcessOptions options = robot("garbage_robot.sh");
  options.warnings = &warnings;
  backends::ProcessSystemInterface backend(options);
  const SignalResult first = backend.execute(signal("goto"));
  CHECK_FALSE(first.ok);
  CHECK(first.error.find("bad line from robot") != std::string::npos);
  CHECK(first.error.find("'this is not json'") != std::string::npos);
  CHECK(first.error.find("invalid JSON") != std::string::npos);
  const SignalResult second = backend.execute(signal("goto"));
  CHECK_FALSE(second.ok);
  CHECK(second.error.find("unknown type \"telemetry\"") != std::string::npos);
}

TEST_CASE("backend process: bad lines between signals are reported and dropped") {
  std::ostringstream warnings;
  backends::ProcessOptions options;
  options.command =
      "echo 'garbage'; echo '{\"type\": \"event\", \"name\": \"ok\"}'; "
      "echo '{\"type\": \"event\", \"args\": []}'; "
      "echo '{\"type\": \"event\", \"name\": \"partial\"}' | tr -d '\\n'";
  options.warnings = &warnings;
  backends::ProcessSystemInterface backend(options);
  const std::vector<ExogenousEvent> events = wait_for_events(backend, 2);
  REQUIRE(events.size() == 2);
  CHECK(events[0].name == "ok");
  CHECK(events[0].positional);
  CHECK(events[1].name == "partial");  // the last line counts without its newline
  CHECK(warnings.str().find("ignoring bad line 'garbage'") != std::string::npos);
  CHECK(warnings.str().find("an event needs a string \"name\"") != std::string::npos);
}

TEST_CASE("backend process: a robot that never answers times out") {
  backends::ProcessSystemInterface backend(robot("silent_robot.sh", 300ms));
  const auto start = std::chrono::steady_clock::now();
  const SignalResult result = backend.execute(signal("goto M1"));
  const auto took = std::chrono::steady_clock::now() - start;
  CHECK_FALSE(result.ok);
  CHECK(result.error == "process: no reply to signal #1 ('goto M1') within 0.3 s");
  CHECK(took >= 300ms);
  CHECK(took < 3s);
}

TEST_CASE("backend process: a cancelled run stops waiting for a robot that never answers") {
  std::atomic<bool> cancel{false};
  backends::ProcessOptions options = robot("silent_robot.sh", 60s);
  options.cancel = &cancel;
  backends::ProcessSystemInterface backend(options);
  std::thread canceller([&cancel] {
    std::this_thread::sleep_for(200ms);
    cancel.store(true);
  });
  const SignalResult result = backend.execute(signal("goto M1"));
  canceller.join();
  CHECK_FALSE(result.ok);
  CHECK(result.error == "process: cancelled while waiting for the reply to signal #1 ('goto M1')");
}

TEST_CASE("backend process: a late reply is dropped, the next reply still matches") {
  backends::ProcessSystemInterface backend(robot("late_robot.sh", 1500ms));
  CHECK_FALSE(backend.execute(signal("first", {"$v"})).ok);
  // The reply to #1 arrives while #2 waits: the id tells them apart.
  const SignalResult second = backend.execute(signal("second", {"$v"}));
  REQUIRE_MESSAGE(second.ok, second.error);
  CHECK(second.bindings.at("$v") == "second");
}

TEST_CASE("backend process: destruction stops a robot that ignores its input and SIGTERM") {
  // The robot runs as a grandchild (`sh -c "sh stubborn_robot.sh"`): the whole process group
  // must go, not only the shell we started.
  const test::ScratchDir dir;
  const std::string pid_file = dir.file("robot.pid");
  const auto start = std::chrono::steady_clock::now();
  {
    backends::ProcessOptions options = robot("stubborn_robot.sh");
    options.command += " " + pid_file;
    options.grace = 200ms;
    backends::ProcessSystemInterface backend(options);
    while (!std::filesystem::exists(pid_file) || std::filesystem::file_size(pid_file) == 0) {
      std::this_thread::sleep_for(10ms);
    }
  }
  CHECK(std::chrono::steady_clock::now() - start < 5s);
  CHECK(no_children());
  pid_t robot_pid = 0;
  std::ifstream(pid_file) >> robot_pid;
  REQUIRE(robot_pid > 0);
  // Killed, the orphaned robot is a zombie until init reaps it (some container inits never
  // do): a zombie counts as gone.
  const auto deadline = std::chrono::steady_clock::now() + 2s;
  while (alive(robot_pid) && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(10ms);
  }
  CHECK_FALSE(alive(robot_pid));
}

TEST_CASE("backend process: specification options and YAGI_PROCESS_TIMEOUT") {
  ::unsetenv("YAGI_PROCESS_TIMEOUT");
  backends::ProcessOptions plain = backends::parse_process_spec(":python3 robot.py --x=1:2");
  CHECK(plain.command == "python3 robot.py --x=1:2");
  CHECK(plain.timeout == 30s);

  const auto with_options = backends::parse_process_spec("[timeout=2.5,grace=0.1]:./robot [a]");
  CHECK(with_options.command == "./robot [a]");
  CHECK(with_options.timeout == 2500ms);
  CHECK(with_options.grace == 100ms);

  ::setenv("YAGI_PROCESS_TIMEOUT", "0.75", 1);
  CHECK(backends::parse_process_spec(":robot").timeout == 750ms);
  CHECK(backends::parse_process_spec("[timeout=4]:robot").timeout == 4s);
  ::setenv("YAGI_PROCESS_TIMEOUT", "soon", 1);
  CHECK_THROWS_WITH_AS(backends::parse_process_spec(":robot"),
                       "YAGI_PROCESS_TIMEOUT 'soon' is not a positive number of seconds",
                       std::runtime_error);
  CHECK(backends::parse_process_spec("[timeout=4]:robot").timeout == 4s);  // env not consulted
  ::unsetenv("YAGI_PROCESS_TIMEOUT");

  CHECK_THROWS_WITH_AS(backends::parse_process_spec("[speed=3]:robot"),
                       doctest::Contains("unknown option 'speed'"), std::runtime_error);
  CHECK_THROWS_WITH_AS(backends::parse_process_spec("[timeout=0]:robot"),
                       doctest::Contains("not a positive number"), std::runtime_error);
  CHECK_THROWS_AS(backends::parse_process_spec("[timeout=1:robot"), std::runtime_error);
  CHECK_THROWS_AS(backends::parse_process_spec(":"), std::runtime_error);
  CHECK_THROWS_AS(backends::parse_process_spec(""), std::runtime_error);
}

TEST_CASE("backend process: created by make_system_interface") {
  const auto backend =
      make_system_interface("process[timeout=5]:python3 " + test::test_data("echo_robot.py"));
  const SignalResult result = backend->execute(signal("read", {"$v"}));
  CHECK(result.ok);
  CHECK(result.bindings.at("$v") == "read/$v");
}

}  // namespace yagi::runtime
