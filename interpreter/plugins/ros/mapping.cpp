#include "mapping.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "json_support.hpp"
#include "signal_template.hpp"

namespace yagi::ros_plugin {

namespace {

using runtime::backends::check_keys;
using runtime::backends::describe_type;
using runtime::backends::get_string;
using runtime::backends::Json;
using runtime::backends::Where;

std::string get_name(const Json& value, const Where& where) {
  std::string text = get_string(value, where);
  if (text.empty()) where.fail("must not be empty");
  return text;
}

double get_seconds(const Json& value, const Where& where, bool zero_allowed) {
  if (!value.is_number()) where.fail("must be a number of seconds, not " + describe_type(value));
  const double seconds = value.get<double>();
  if (seconds < 0 || (!zero_allowed && seconds == 0)) {
    where.fail(std::string("must be ") + (zero_allowed ? "non-negative" : "positive") + ", not " +
               value.dump());
  }
  return seconds;
}

const Json& required(const Json& object, const char* key, const Where& where) {
  if (!object.contains(key)) where.fail(std::string("missing key '") + key + "'");
  return object[key];
}

Pattern get_pattern(const Json& value, const Where& where) {
  const std::string source = get_string(value, where);
  try {
    return Pattern{source, std::regex(source, std::regex::ECMAScript)};
  } catch (const std::regex_error& error) {
    where.fail("bad regular expression '" + source + "': " + error.what());
  }
}

const MessageInfo& get_message_type(const Json& value, const Where& where) {
  const std::string type = get_string(value, where);
  const MessageInfo* info = find_message(type);
  if (info == nullptr) {
    where.fail("unsupported message type '" + type + "' (supported: " + message_type_list() + ")");
  }
  return *info;
}

const ServiceInfo& get_service_type(const Json& value, const Where& where) {
  const std::string type = get_string(value, where);
  const ServiceInfo* info = find_service(type);
  if (info == nullptr) {
    where.fail("unsupported service type '" + type + "' (supported: " + service_type_list() + ")");
  }
  return *info;
}

FieldSource get_source(const Json& value, const MessageInfo& type, const Where& where) {
  const std::string text = get_string(value, where);
  if (type.field(text) != nullptr) return FieldSource{text, std::nullopt};
  const size_t dot = text.find('.');
  if (dot != std::string::npos && dot + 1 < text.size()) {
    const FieldInfo* base = type.field(text.substr(0, dot));
    if (base != nullptr && base->kind == FieldKind::kString) {
      return FieldSource{base->name, text.substr(dot + 1)};
    }
  }
  where.fail("no field '" + text + "' in " + type.type + " (fields: " + type.field_list() +
             "; 'FIELD.KEY' reads KEY of the JSON object in a string field)");
}

Bindings get_bindings(const Json& value, const MessageInfo& type, const Where& where) {
  if (!value.is_object()) where.fail("must be an object, not " + describe_type(value));
  Bindings bindings;
  for (const auto& [key, source] : value.items()) {
    const std::string variable = key.starts_with('$') ? key : "$" + key;
    bindings.emplace_back(variable, get_source(source, type, where / key));
  }
  return bindings;
}

FieldTemplates get_templates(const Json& value, const MessageInfo& type, const Pattern& match,
                             const Where& where) {
  if (!value.is_object()) where.fail("must be an object, not " + describe_type(value));
  FieldTemplates templates;
  for (const auto& [field, text_json] : value.items()) {
    const Where field_where = where / field;
    const FieldInfo* info = type.field(field);
    if (info == nullptr) {
      field_where.fail("no field '" + field + "' in " + type.type +
                       " (fields: " + type.field_list() + ")");
    }
    std::string text;
    if (text_json.is_string()) {
      text = text_json.get<std::string>();
    } else if (text_json.is_boolean() || text_json.is_number()) {
      text = text_json.dump();
    } else {
      field_where.fail("must be a string, number or boolean, not " + describe_type(text_json));
    }
    const int highest = runtime::backends::highest_group(text);
    if (highest > static_cast<int>(match.regex.mark_count())) {
      field_where.fail("uses $" + std::to_string(highest) + " but '" + match.source + "' has " +
                       std::to_string(match.regex.mark_count()) + " capture group(s)");
    }
    std::string reason;
    if (highest < 0 && !check_value(info->kind, text, reason)) {
      field_where.fail(reason + ", but " + field + " is " + kind_name(info->kind));
    }
    templates.emplace_back(field, text);
  }
  return templates;
}

PublishRule parse_publish(const Json& json, const Pattern& match, const Where& where) {
  check_keys(json, where, {"topic", "type", "fields", "wait_for_subscribers"});
  PublishRule rule;
  rule.topic = get_name(required(json, "topic", where), where / "topic");
  rule.type = &get_message_type(required(json, "type", where), where / "type");
  if (json.contains("fields")) {
    rule.fields = get_templates(json["fields"], *rule.type, match, where / "fields");
  }
  if (json.contains("wait_for_subscribers")) {
    rule.wait_for_subscribers =
        get_seconds(json["wait_for_subscribers"], where / "wait_for_subscribers", true);
  }
  return rule;
}

ReplyRule parse_reply(const Json& json, const Where& where) {
  check_keys(json, where, {"topic", "type", "timeout", "bind"});
  ReplyRule rule;
  rule.topic = get_name(required(json, "topic", where), where / "topic");
  rule.type = &get_message_type(required(json, "type", where), where / "type");
  if (json.contains("timeout"))
    rule.timeout = get_seconds(json["timeout"], where / "timeout", false);
  if (json.contains("bind")) rule.bind = get_bindings(json["bind"], *rule.type, where / "bind");
  return rule;
}

CallRule parse_call(const Json& json, const Pattern& match, const Where& where) {
  check_keys(json, where, {"service", "type", "fields", "timeout", "bind", "require_success"});
  CallRule rule;
  rule.service = get_name(required(json, "service", where), where / "service");
  rule.type = &get_service_type(required(json, "type", where), where / "type");
  if (json.contains("fields")) {
    rule.fields = get_templates(json["fields"], rule.type->request, match, where / "fields");
  }
  if (json.contains("timeout"))
    rule.timeout = get_seconds(json["timeout"], where / "timeout", false);
  if (json.contains("bind")) {
    rule.bind = get_bindings(json["bind"], rule.type->response, where / "bind");
  }
  const bool has_success = rule.type->response.field("success") != nullptr;
  rule.require_success = has_success;
  if (json.contains("require_success")) {
    const Json& value = json["require_success"];
    if (!value.is_boolean()) {
      (where / "require_success").fail("must be a boolean, not " + describe_type(value));
    }
    if (!has_success) {
      (where / "require_success").fail("the response of " + rule.type->type + " has no success");
    }
    rule.require_success = value.get<bool>();
  }
  return rule;
}

SignalRule parse_signal(const Json& json, const Where& where) {
  check_keys(json, where, {"match", "publish", "reply", "call", "sleep"});
  SignalRule rule{
      where.path, get_pattern(required(json, "match", where), where / "match"), {}, {}, {}, 0};
  if (json.contains("call") && (json.contains("publish") || json.contains("reply"))) {
    where.fail("'call' cannot be combined with 'publish' or 'reply'");
  }
  if (json.contains("publish"))
    rule.publish = parse_publish(json["publish"], rule.match, where / "publish");
  if (json.contains("reply")) rule.reply = parse_reply(json["reply"], where / "reply");
  if (json.contains("call")) rule.call = parse_call(json["call"], rule.match, where / "call");
  if (json.contains("sleep")) rule.sleep = get_seconds(json["sleep"], where / "sleep", true);
  return rule;
}

EventRule parse_event(const Json& json, const Where& where) {
  check_keys(json, where, {"topic", "type", "event", "args"});
  EventRule rule;
  rule.where = where.path;
  rule.topic = get_name(required(json, "topic", where), where / "topic");
  rule.type = &get_message_type(required(json, "type", where), where / "type");
  rule.event = get_name(required(json, "event", where), where / "event");
  const Where args_where = where / "args";
  const Json args = json.contains("args") ? json["args"] : Json();
  if (args.is_null()) {
    rule.positional = true;
  } else if (args.is_array()) {
    rule.positional = true;
    for (size_t i = 0; i < args.size(); ++i) {
      rule.by_position.push_back(get_source(args[i], *rule.type, args_where[i]));
    }
  } else if (args.is_object()) {
    for (const auto& [key, source] : args.items()) {
      const std::string parameter = key.starts_with('$') ? key : "$" + key;
      rule.by_name.emplace_back(parameter, get_source(source, *rule.type, args_where / key));
    }
  } else {
    args_where.fail("must be an object (parameter → field), an array of fields or absent, not " +
                    describe_type(args));
  }
  return rule;
}

}  // namespace

std::string read_field(const FieldSource& source, const Fields& message) {
  const auto found = message.find(source.field);
  if (found == message.end()) throw std::runtime_error("no field '" + source.field + "'");
  if (!source.json_key) return found->second;
  Json object;
  try {
    object = Json::parse(found->second);
  } catch (const Json::parse_error& error) {
    throw std::runtime_error("field '" + source.field + "' is not JSON (" +
                             runtime::backends::parse_error_text(error) + ")");
  }
  if (!object.is_object()) {
    throw std::runtime_error("field '" + source.field + "' is not a JSON object but " +
                             describe_type(object));
  }
  if (!object.contains(*source.json_key)) {
    throw std::runtime_error("field '" + source.field + "' has no key '" + *source.json_key + "'");
  }
  const Json& value = object[*source.json_key];
  if (value.is_string()) return value.get<std::string>();
  if (value.is_number() || value.is_boolean()) return value.dump();
  throw std::runtime_error("key '" + *source.json_key + "' of field '" + source.field + "' is " +
                           describe_type(value) + ", expected a string, number or boolean");
}

Mapping parse_mapping(const std::string& text, const std::string& origin) {
  const Json json = runtime::backends::parse_json(text, origin);
  const Where top{origin, ""};
  check_keys(json, top, {"node", "master_uri", "master_timeout", "unmatched", "signals", "events"});
  Mapping mapping;
  if (json.contains("node")) mapping.node = get_name(json["node"], top / "node");
  if (json.contains("master_uri"))
    mapping.master_uri = get_name(json["master_uri"], top / "master_uri");
  if (json.contains("master_timeout")) {
    mapping.master_timeout = get_seconds(json["master_timeout"], top / "master_timeout", false);
  }
  if (json.contains("unmatched")) {
    const std::string value = get_string(json["unmatched"], top / "unmatched");
    if (value != "fail" && value != "ignore") {
      (top / "unmatched").fail("must be \"fail\" or \"ignore\", not '" + value + "'");
    }
    mapping.unmatched_fails = value == "fail";
  }
  const auto each = [&](const char* key, auto&& parse_one) {
    if (!json.contains(key)) return;
    const Where where = top / key;
    const Json& list = json[key];
    if (!list.is_array()) where.fail("must be an array, not " + describe_type(list));
    for (size_t i = 0; i < list.size(); ++i) parse_one(list[i], where[i]);
  };
  each("signals", [&](const Json& item, const Where& where) {
    mapping.signals.push_back(parse_signal(item, where));
  });
  each("events", [&](const Json& item, const Where& where) {
    mapping.events.push_back(parse_event(item, where));
  });
  return mapping;
}

Mapping load_mapping(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw std::runtime_error("ros: cannot read mapping '" + path + "'");
  std::ostringstream text;
  text << file.rdbuf();
  return parse_mapping(text.str(), path);
}

const SignalRule* find_rule(const Mapping& mapping, const std::string& signal,
                            std::smatch& groups) {
  for (const SignalRule& rule : mapping.signals) {
    if (std::regex_search(signal, groups, rule.match.regex)) return &rule;
  }
  return nullptr;
}

Fields expand_fields(const FieldTemplates& templates, const MessageInfo& type,
                     const std::smatch& groups) {
  Fields fields;
  for (const auto& [field, text] : templates) {
    std::string value = runtime::backends::substitute_groups(text, groups);
    const FieldInfo* info = type.field(field);
    std::string reason;
    if (info != nullptr && !check_value(info->kind, value, reason)) {
      throw std::runtime_error("field '" + field + "' of " + type.type + ": " + reason);
    }
    fields[field] = std::move(value);
  }
  return fields;
}

}  // namespace yagi::ros_plugin
