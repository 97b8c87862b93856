// make_system_interface: the `--backend` specification → a backend.

#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "console_backend.hpp"
#include "plugin_backend.hpp"
#include "process_backend.hpp"
#include "sim_backend.hpp"
#include "yagi/runtime/system_interface.hpp"

namespace yagi::runtime {

std::unique_ptr<SystemInterface> make_system_interface(const std::string& spec,
                                                       const std::atomic<bool>* cancel) {
  return make_system_interface(spec, ConsoleStreams{&std::cin, &std::cerr, &std::cerr}, cancel);
}

std::unique_ptr<SystemInterface> make_system_interface(const std::string& spec,
                                                       const ConsoleStreams& console,
                                                       const std::atomic<bool>* cancel) {
  // The kind ends at the first ':' (or, for process options, at the '[').
  const size_t end = spec.find_first_of(":[");
  const std::string kind = spec.substr(0, end);
  const std::string rest = end == std::string::npos ? "" : spec.substr(end);
  const std::string argument = rest.starts_with(':') ? rest.substr(1) : "";
  if (kind == "console" && rest.empty()) {
    // Signals and prompts share stderr: stdout stays the program's own output (`F;`, the
    // printed state), so `yagi run … < answers > out` captures exactly that.
    return std::make_unique<backends::ConsoleSystemInterface>(*console.input, *console.signals,
                                                              *console.prompts);
  }
  if (kind == "sim" && rest.starts_with(':') && !argument.empty()) {
    return std::make_unique<backends::SimSystemInterface>(backends::load_sim_script(argument));
  }
  if (kind == "process") {
    backends::ProcessOptions options = backends::parse_process_spec(rest);
    options.cancel = cancel;
    return std::make_unique<backends::ProcessSystemInterface>(std::move(options));
  }
  if (kind == "plugin" && rest.starts_with(':') && !argument.empty()) {
    // The path ends at the next ':'; everything after it, colons included, is the config.
    const size_t colon = argument.find(':');
    return backends::load_plugin(argument.substr(0, colon),
                                 colon == std::string::npos ? "" : argument.substr(colon + 1));
  }
  if (kind == "ros" && rest.starts_with(':') && !argument.empty()) {
    // The ROS plug-in ships with yagi (docs/ros.md); the argument is its mapping file.
    std::string plugin;
    try {
      plugin = backends::find_bundled_plugin(
          "libyagi_ros_plugin.so", "YAGI_ROS_PLUGIN",
          "; it is built only where the ROS development packages are installed (docs/ros.md)");
    } catch (const std::runtime_error& error) {
      throw std::runtime_error(std::string("ros: ") + error.what());
    }
    try {
      return backends::load_plugin(plugin, argument);
    } catch (const std::runtime_error& error) {
      // "plugin: 'PATH' failed to start: WHY" → "ros: WHY": the path is not the user's.
      const std::string text = error.what();
      const std::string marker = "failed to start: ";
      const size_t at = text.find(marker);
      if (at == std::string::npos) throw;
      const std::string why = text.substr(at + marker.size());
      throw std::runtime_error(why.starts_with("ros: ") ? why : "ros: " + why);
    }
  }
  if (kind == "console" || kind == "sim" || kind == "plugin" || kind == "ros") {
    throw std::runtime_error(
        "malformed backend '" + spec +
        "'; expected console, sim:FILE, process:COMMAND, plugin:PATH or ros:MAPPING");
  }
  throw std::runtime_error(
      "unknown backend '" + kind +
      "'; expected console, sim:FILE, process:COMMAND, plugin:PATH or ros:MAPPING");
}

std::optional<std::string> scenario_beside(const std::string& program_path) {
  namespace fs = std::filesystem;
  const fs::path program(program_path);
  if (!program.has_filename()) return std::nullopt;
  fs::path scenario = program;
  scenario.replace_extension(".sim.json");
  std::error_code error;
  if (!fs::is_regular_file(scenario, error)) return std::nullopt;
  return scenario.string();
}

}  // namespace yagi::runtime
