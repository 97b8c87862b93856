#pragma once

// JSON helpers shared by the sim and process backends and the ROS plug-in: parse errors with
// line and column, errors naming the JSON path of a bad value, and the one event format
// ({"name": …, "args": {…} or […]}).

#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "yagi/runtime/system_interface.hpp"

namespace yagi::runtime::backends {

/// Objects keep their keys in file order, so reports list arguments as written.
using Json = nlohmann::ordered_json;

/// Parses `text`; on a syntax error throws std::runtime_error
/// "ORIGIN:LINE:COLUMN: invalid JSON: …".
Json parse_json(const std::string& text, const std::string& origin);

/// nlohmann's description of a parse error without its "[json.exception…] parse error at
/// line 1, column 2: " prefix, for messages that give the location their own way.
std::string parse_error_text(const Json::parse_error& error);

/// An event from its name and `args`: an object maps parameter names to values (a missing
/// leading `$` is added), an array gives values by position, null means no values. Values
/// must be strings. Throws std::runtime_error mentioning `where` on anything else.
ExogenousEvent make_event(const std::string& name, const Json& args, const std::string& where);

/// The JSON type of `value`, for error messages ("a number", "an object").
std::string describe_type(const Json& value);

/// Error context for validating a file: its name and the JSON path of the value being read
/// ("answers[2].match").
struct Where {
  const std::string& origin;
  std::string path;

  Where operator/(const std::string& key) const {
    return {origin, path.empty() ? key : path + "." + key};
  }
  Where operator[](size_t index) const {
    return {origin, path + "[" + std::to_string(index) + "]"};
  }
  /// Throws std::runtime_error "ORIGIN: PATH: MESSAGE".
  [[noreturn]] void fail(const std::string& message) const;
  std::string text() const { return origin + ": " + path; }
};

/// Fails at `where` unless `object` is an object whose keys are all in `allowed`.
void check_keys(const Json& object, const Where& where, const std::set<std::string>& allowed);

/// The string at `where`; fails when it is another type.
std::string get_string(const Json& value, const Where& where);

}  // namespace yagi::runtime::backends
