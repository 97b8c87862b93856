#include "sim_script.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "json_support.hpp"

namespace yagi::runtime::backends {

namespace {

uint64_t get_count(const Json& value, const Where& where) {
  if (!value.is_number_unsigned()) {
    where.fail("must be a non-negative integer, not " +
               (value.is_number() ? value.dump() : describe_type(value)));
  }
  return value.get<uint64_t>();
}

SimPattern get_pattern(const Json& value, const Where& where) {
  const std::string source = get_string(value, where);
  try {
    return SimPattern{source, std::regex(source, std::regex::ECMAScript)};
  } catch (const std::regex_error& error) {
    where.fail("bad regular expression '" + source + "': " + error.what());
  }
}

void check_groups(const std::string& text, const SimPattern& pattern, const Where& where) {
  const int highest = highest_group(text);
  if (highest > static_cast<int>(pattern.regex.mark_count())) {
    where.fail("uses $" + std::to_string(highest) + " but '" + pattern.source + "' has " +
               std::to_string(pattern.regex.mark_count()) + " capture group(s)");
  }
}

SimAnswer parse_answer(const Json& json, const Where& where) {
  check_keys(json, where, {"match", "bind", "times", "error"});
  if (!json.contains("match")) where.fail("missing key 'match'");
  SimAnswer answer{get_pattern(json["match"], where / "match"), {}, {}, {}};
  if (json.contains("bind")) {
    const Where bind_where = where / "bind";
    const Json& bind = json["bind"];
    if (!bind.is_object()) bind_where.fail("must be an object, not " + describe_type(bind));
    for (const auto& [variable, value] : bind.items()) {
      const Where value_where = bind_where / variable;
      if (!variable.starts_with('$')) value_where.fail("variable names start with '$'");
      std::string text = get_string(value, value_where);
      check_groups(text, answer.match, value_where);
      answer.bind.emplace_back(variable, std::move(text));
    }
  }
  if (json.contains("times")) answer.times = get_count(json["times"], where / "times");
  if (json.contains("error")) answer.error = get_string(json["error"], where / "error");
  return answer;
}

SimEvent parse_event(const Json& json, const Where& where) {
  check_keys(json, where, {"after_step", "on_signal", "name", "args", "times"});
  SimEvent event;
  if (json.contains("after_step") == json.contains("on_signal")) {
    where.fail("needs exactly one of 'after_step' and 'on_signal'");
  }
  if (json.contains("after_step")) {
    event.after_step = get_count(json["after_step"], where / "after_step");
    if (json.contains("times")) where.fail("'times' applies only to on_signal events");
  } else {
    event.on_signal = get_pattern(json["on_signal"], where / "on_signal");
    if (json.contains("times")) event.times = get_count(json["times"], where / "times");
  }
  if (!json.contains("name")) where.fail("missing key 'name'");
  const std::string name = get_string(json["name"], where / "name");
  event.event = make_event(name, json.contains("args") ? json["args"] : Json(), where.text());
  if (event.on_signal) {
    for (const auto& [parameter, value] : event.event.by_name) {
      check_groups(value, *event.on_signal, where / "args");
    }
    for (const std::string& value : event.event.by_position) {
      check_groups(value, *event.on_signal, where / "args");
    }
  }
  return event;
}

}  // namespace

SimScript parse_sim_script(const std::string& text, const std::string& origin) {
  const Json json = parse_json(text, origin);
  const Where top{origin, ""};
  check_keys(json, top, {"answers", "events"});
  SimScript script;
  const auto each = [&](const char* key, auto&& parse_one) {
    if (!json.contains(key)) return;
    const Where where{origin, key};
    const Json& list = json[key];
    if (!list.is_array()) where.fail("must be an array, not " + describe_type(list));
    for (size_t i = 0; i < list.size(); ++i) parse_one(list[i], where[i]);
  };
  each("answers", [&](const Json& item, const Where& where) {
    script.answers.push_back(parse_answer(item, where));
  });
  each("events", [&](const Json& item, const Where& where) {
    script.events.push_back(parse_event(item, where));
  });
  return script;
}

SimScript load_sim_script(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw std::runtime_error("sim: cannot read '" + path + "'");
  std::ostringstream text;
  text << file.rdbuf();
  return parse_sim_script(text.str(), path);
}

}  // namespace yagi::runtime::backends
