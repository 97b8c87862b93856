#pragma once

// Hash combination for configurations (duplicate pruning in search). Only membership in the
// visited set depends on these hashes, never the order of exploration.

#include <cstddef>
#include <functional>
#include <string_view>

namespace yagi::runtime::engine {

inline size_t hash_combine(size_t seed, size_t value) {
  return seed ^ (value + 0x9e3779b97f4a7c15ULL + (seed << 6) + (seed >> 2));
}

inline size_t hash_combine(size_t seed, std::string_view text) {
  return hash_combine(seed, std::hash<std::string_view>()(text));
}

}  // namespace yagi::runtime::engine
