#include "settings.hpp"

namespace yagi::lsp {
namespace {

using json = nlohmann::json;

class Reader {
 public:
  explicit Reader(std::vector<std::string>& problems) : problems_(problems) {}

  /// The member `key` of `object` when it is an object; null (and a problem when it is set
  /// but is no object) otherwise.
  const json* object(const json& object, const char* key, const std::string& path) {
    const json* value = member(object, key);
    if (value == nullptr || value->is_null()) return nullptr;
    if (!value->is_object()) {
      problems_.push_back("`" + path + "` must be an object");
      return nullptr;
    }
    return value;
  }

  void boolean(const json& object, const char* key, const std::string& path, bool& out) {
    const json* value = member(object, key);
    if (value == nullptr) return;
    if (value->is_boolean()) {
      out = value->get<bool>();
    } else {
      problems_.push_back("`" + path + "` must be true or false");
    }
  }

  /// A string, or null for "none".
  void optional_string(const json& object, const char* key, const std::string& path,
                       std::optional<std::string>& out) {
    const json* value = member(object, key);
    if (value == nullptr) return;
    if (value->is_null() || (value->is_string() && value->get<std::string>().empty())) {
      out.reset();
    } else if (value->is_string()) {
      out = value->get<std::string>();
    } else {
      problems_.push_back("`" + path + "` must be a string or null");
    }
  }

  void string(const json& object, const char* key, const std::string& path, std::string& out) {
    const json* value = member(object, key);
    if (value == nullptr) return;
    if (value->is_string()) {
      out = value->get<std::string>();
    } else if (value->is_null()) {
      out.clear();
    } else {
      problems_.push_back("`" + path + "` must be a string");
    }
  }

  void optional_integer(const json& object, const char* key, const std::string& path,
                        std::optional<int64_t>& out) {
    const json* value = member(object, key);
    if (value == nullptr) return;
    if (value->is_null()) {
      out.reset();
    } else if (value->is_number_integer()) {
      out = value->get<int64_t>();
    } else {
      problems_.push_back("`" + path + "` must be an integer or null");
    }
  }

  void problem(std::string text) { problems_.push_back(std::move(text)); }

 private:
  static const json* member(const json& object, const char* key) {
    const auto it = object.find(key);
    return it == object.end() ? nullptr : &*it;
  }

  std::vector<std::string>& problems_;
};

}  // namespace

SettingsUpdate parse_settings(const json& options, const Settings& current) {
  SettingsUpdate out{current, {}};
  if (!options.is_object()) return out;
  Settings& s = out.settings;
  Reader read(out.problems);
  if (const json* lint = read.object(options, "lint", "lint")) {
    read.optional_string(*lint, "configPath", "lint.configPath", s.lint_config_path);
  }
  if (const json* hints = read.object(options, "inlayHints", "inlayHints")) {
    read.boolean(*hints, "enabled", "inlayHints.enabled", s.inlay_hints);
  }
  if (const json* run = read.object(options, "run", "run")) {
    read.string(*run, "backend", "run.backend", s.run.backend);
    read.optional_integer(*run, "seed", "run.seed", s.run.seed);
    std::string choice = s.run.choice;
    read.string(*run, "choice", "run.choice", choice);
    if (choice == "random" || choice == "first") {
      s.run.choice = choice;
    } else if (choice.empty()) {
      s.run.choice = "random";
    } else {
      read.problem("`run.choice` must be \"random\" or \"first\"");
    }
  }
  read.boolean(options, "workspaceTrusted", "workspaceTrusted", s.workspace_trusted);
  return out;
}

json configuration_section(const json& params) {
  if (!params.is_object()) return nullptr;
  const auto settings = params.find("settings");
  if (settings == params.end() || !settings->is_object()) return nullptr;
  const auto yagi = settings->find("yagi");
  if (yagi != settings->end() && yagi->is_object()) return *yagi;
  return *settings;
}

}  // namespace yagi::lsp
