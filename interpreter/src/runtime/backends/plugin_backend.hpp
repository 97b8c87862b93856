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

}  // namespace yagi::runtime::backends
