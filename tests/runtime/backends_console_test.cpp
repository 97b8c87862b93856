#include <doctest/doctest.h>

#include <sstream>

#include "runtime/backends/console_backend.hpp"

namespace yagi::runtime {

namespace {

SignalRequest setting(std::string signal, std::vector<std::string> externals) {
  SignalRequest request;
  request.action = "read";
  request.signal = std::move(signal);
  request.externals = std::move(externals);
  return request;
}

}  // namespace

TEST_CASE("backend console: prints the signal and reads one answer per external") {
  std::istringstream input("green\r\noff\nleft over\n");
  std::ostringstream signals;
  std::ostringstream prompts;
  backends::ConsoleSystemInterface console(input, signals, prompts);

  CHECK(console.execute(setting("goto M1", {})).ok);
  const SignalResult result = console.execute(setting("read light", {"$color", "$state"}));
  CHECK(result.ok);
  CHECK(result.bindings ==
        std::map<std::string, std::string>{{"$color", "green"}, {"$state", "off"}});
  CHECK(signals.str() == "goto M1\nread light\n");
  CHECK(prompts.str() == "$color? $state? ");
  CHECK(console.poll_events(2).empty());
}

TEST_CASE("backend console: end of input fails the action") {
  std::istringstream input("only one\n");
  std::ostringstream out;
  backends::ConsoleSystemInterface console(input, out, out);
  const SignalResult result = console.execute(setting("read", {"$color", "$state"}));
  CHECK_FALSE(result.ok);
  CHECK(result.error == "no answer for $state (end of input)");
}

TEST_CASE("backend console: ':event' at a prompt queues an event and asks again") {
  std::istringstream input(
      ":event game_state PRODUCTION\n"
      ":event\n"
      ":event machine \"M1 west\" idle\n"
      ":events are not an event\n");
  std::ostringstream signals;
  std::ostringstream prompts;
  backends::ConsoleSystemInterface console(input, signals, prompts);
  const SignalResult result = console.execute(setting("ask", {"$answer"}));
  CHECK(result.ok);
  CHECK(result.bindings.at("$answer") == ":events are not an event");

  const std::vector<ExogenousEvent> events = console.poll_events(1);
  REQUIRE(events.size() == 2);
  CHECK(events[0].name == "game_state");
  CHECK(events[0].positional);
  CHECK(events[0].by_position == std::vector<std::string>{"PRODUCTION"});
  CHECK(events[1].name == "machine");
  CHECK(events[1].by_position == std::vector<std::string>{"M1 west", "idle"});
  CHECK(console.poll_events(2).empty());
  CHECK(prompts.str().find("usage: :event NAME value...") != std::string::npos);
}

TEST_CASE("backend console: event lines are parsed with quoted values") {
  ExogenousEvent event;
  CHECK(backends::parse_console_event("  start  ", event).empty());
  CHECK(event.name == "start");
  CHECK(event.by_position.empty());
  CHECK(backends::parse_console_event("e \"\" \"a b\"", event).empty());
  CHECK(event.by_position == std::vector<std::string>{"", "a b"});
  CHECK_FALSE(backends::parse_console_event("e \"open", event).empty());
}

}  // namespace yagi::runtime
