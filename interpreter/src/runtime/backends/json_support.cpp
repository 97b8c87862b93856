#include "json_support.hpp"

#include <stdexcept>

namespace yagi::runtime::backends {

namespace {

/// nlohmann reports a byte offset (one past the offending byte); people want line:column.
std::string line_column(const std::string& text, size_t byte) {
  size_t line = 1;
  size_t column = 1;
  const size_t end = byte > 0 ? std::min(byte - 1, text.size()) : 0;
  for (size_t i = 0; i < end; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return std::to_string(line) + ":" + std::to_string(column);
}

}  // namespace

Json parse_json(const std::string& text, const std::string& origin) {
  try {
    return Json::parse(text);
  } catch (const Json::parse_error& error) {
    // The usual FILE:LINE:COLUMN form, which editors and terminals turn into links.
    throw std::runtime_error(origin + ":" + line_column(text, error.byte) +
                             ": invalid JSON: " + parse_error_text(error));
  }
}

std::string parse_error_text(const Json::parse_error& error) {
  const std::string message = error.what();
  const size_t colon = message.find(": ");
  return colon == std::string::npos ? message : message.substr(colon + 2);
}

std::string describe_type(const Json& value) {
  switch (value.type()) {
    case Json::value_t::null:
      return "null";
    case Json::value_t::object:
      return "an object";
    case Json::value_t::array:
      return "an array";
    case Json::value_t::string:
      return "a string";
    case Json::value_t::boolean:
      return "a boolean";
    default:
      return "a number";
  }
}

void Where::fail(const std::string& message) const {
  throw std::runtime_error(origin + ": " + (path.empty() ? "" : path + ": ") + message);
}

void check_keys(const Json& object, const Where& where, const std::set<std::string>& allowed) {
  if (!object.is_object()) where.fail("must be an object, not " + describe_type(object));
  for (const auto& [key, value] : object.items()) {
    if (allowed.count(key) == 0) {
      std::string list;
      for (const std::string& name : allowed) list += (list.empty() ? "" : ", ") + name;
      where.fail("unknown key '" + key + "' (expected " + list + ")");
    }
  }
}

std::string get_string(const Json& value, const Where& where) {
  if (!value.is_string()) where.fail("must be a string, not " + describe_type(value));
  return value.get<std::string>();
}

ExogenousEvent make_event(const std::string& name, const Json& args, const std::string& where) {
  ExogenousEvent event;
  event.name = name;
  const auto value_of = [&](const Json& value, const std::string& which) {
    if (!value.is_string()) {
      throw std::runtime_error(where + ": event " + name + " argument " + which +
                               " must be a string, not " + describe_type(value));
    }
    return value.get<std::string>();
  };
  if (args.is_null()) {
    event.positional = true;
  } else if (args.is_array()) {
    event.positional = true;
    for (size_t i = 0; i < args.size(); ++i) {
      event.by_position.push_back(value_of(args[i], "#" + std::to_string(i + 1)));
    }
  } else if (args.is_object()) {
    for (const auto& [key, value] : args.items()) {
      const std::string parameter = key.starts_with('$') ? key : "$" + key;
      event.by_name.emplace_back(parameter, value_of(value, parameter));
    }
  } else {
    throw std::runtime_error(where + ": event " + name +
                             " args must be an object or an array, not " + describe_type(args));
  }
  return event;
}

}  // namespace yagi::runtime::backends
