#pragma once

// `--backend plugin:PATH.so[:CONFIG]`: a backend from a shared library that exports
// YAGI_SYSTEM_INTERFACE_FACTORY. The wrapper owns the library handle, so the code of the
// plug-in's object stays loaded until after the object is deleted.

#include <memory>
#include <string>

#include "yagi/runtime/system_interface.hpp"

namespace yagi::runtime::backends {

/// Loads `path` (a path without '/' is taken relative to the current directory, not searched
/// for on the library path), calls its factory with `config`. Throws std::runtime_error when
/// the library, the symbol or the factory fails.
std::unique_ptr<SystemInterface> load_plugin(const std::string& path, const std::string& config);

/// Where a plug-in that ships with yagi (`file_name`, e.g. "libyagi_ros_plugin.so") is: the
/// path in the environment variable `variable` when it is set; else beside the running
/// executable (the build tree); else in `../lib/yagi/` next to it (an installed tree). Throws
/// std::runtime_error listing the places tried, with `missing_hint` appended.
std::string find_bundled_plugin(const std::string& file_name, const std::string& variable,
                                const std::string& missing_hint);

}  // namespace yagi::runtime::backends
