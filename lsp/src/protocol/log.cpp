#include "protocol/log.hpp"

#include <cstdio>

namespace yagi::lsp::protocol {

void log_line(std::string_view message) {
  std::fprintf(stderr, "yagi-lsp: %.*s\n", static_cast<int>(message.size()), message.data());
  std::fflush(stderr);
}

}  // namespace yagi::lsp::protocol
