#include "plugin_backend.hpp"

#include <dlfcn.h>

#include <unistd.h>

#include <cstdlib>
#include <exception>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <system_error>

namespace yagi::runtime::backends {

namespace {

class PluginSystemInterface : public SystemInterface {
 public:
  PluginSystemInterface(void* handle, SystemInterface* inner) : handle_(handle), inner_(inner) {}
  ~PluginSystemInterface() override {
    inner_.reset();  // the destructor's code lives in the library: run it before dlclose
    dlclose(handle_);
  }
  PluginSystemInterface(const PluginSystemInterface&) = delete;
  PluginSystemInterface& operator=(const PluginSystemInterface&) = delete;

  // A plug-in is foreign code: an exception from it fails the action instead of the run.
  SignalResult execute(const SignalRequest& request) override {
    try {
      return inner_->execute(request);
    } catch (const std::exception& error) {
      return SignalResult{false, std::string("plugin: ") + error.what(), {}};
    } catch (...) {
      return SignalResult{false, "plugin: unknown exception", {}};
    }
  }

  std::vector<ExogenousEvent> poll_events(uint64_t step) override {
    try {
      return inner_->poll_events(step);
    } catch (const std::exception& error) {
      std::cerr << "yagi: plugin: poll_events failed: " << error.what() << '\n';
    } catch (...) {
      std::cerr << "yagi: plugin: poll_events failed: unknown exception\n";
    }
    return {};
  }

 private:
  void* handle_;
  std::unique_ptr<SystemInterface> inner_;
};

std::string last_dl_error() {
  const char* error = dlerror();
  return error != nullptr ? error : "unknown error";
}

}  // namespace

std::unique_ptr<SystemInterface> load_plugin(const std::string& path, const std::string& config) {
  const std::string file = path.find('/') == std::string::npos ? "./" + path : path;
  // RTLD_LOCAL: two plug-ins may define the same names without clashing.
  void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    throw std::runtime_error("plugin: cannot load '" + path + "': " + last_dl_error());
  }
  dlerror();
  void* symbol = dlsym(handle, YAGI_SYSTEM_INTERFACE_FACTORY);
  if (symbol == nullptr) {
    const std::string error = last_dl_error();
    dlclose(handle);
    throw std::runtime_error("plugin: '" + path + "' does not export " +
                             YAGI_SYSTEM_INTERFACE_FACTORY + ": " + error);
  }
  // dlsym returns an object pointer; POSIX guarantees it converts to a function pointer.
  const auto factory = reinterpret_cast<yagi_create_system_interface_fn>(symbol);
  char error[1024] = {};
  SystemInterface* inner = nullptr;
  try {
    inner = factory(config.c_str(), error, sizeof error);
  } catch (const std::exception& exception) {
    dlclose(handle);
    throw std::runtime_error("plugin: '" + path + "' failed to start: " + exception.what());
  }
  if (inner == nullptr) {
    dlclose(handle);
    error[sizeof error - 1] = '\0';  // a careless plug-in may fill the buffer to the end
    throw std::runtime_error("plugin: '" + path + "' failed to start: " +
                             (error[0] != '\0' ? error : "no reason given"));
  }
  return std::make_unique<PluginSystemInterface>(handle, inner);
}

std::string find_bundled_plugin(const std::string& file_name, const std::string& variable,
                                const std::string& missing_hint) {
  namespace fs = std::filesystem;
  if (const char* chosen = std::getenv(variable.c_str()); chosen != nullptr && *chosen != '\0') {
    return chosen;
  }
  std::error_code error;
  const fs::path executable = fs::read_symlink("/proc/self/exe", error);
  std::string tried;
  if (!error) {
    const fs::path directory = executable.parent_path();
    for (const fs::path& candidate :
         {directory / file_name, directory.parent_path() / "lib" / "yagi" / file_name}) {
      if (fs::exists(candidate, error)) return candidate.string();
      tried += (tried.empty() ? "" : ", ") + candidate.string();
    }
  }
  throw std::runtime_error("cannot find " + file_name + " (looked in " +
                           (tried.empty() ? "no place: the executable is unknown" : tried) +
                           "; set " + variable + " to its path)" + missing_hint);
}

}  // namespace yagi::runtime::backends
