#include "protocol/stdio.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "protocol/log.hpp"

namespace yagi::lsp::protocol {

StdioChannel isolate_stdio() {
  const int input = ::fcntl(STDIN_FILENO, F_DUPFD_CLOEXEC, 3);
  const int output = ::fcntl(STDOUT_FILENO, F_DUPFD_CLOEXEC, 3);
  const int null = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
  if (input < 0 || output < 0 || null < 0) {
    log_line("cannot move the protocol off stdin/stdout: " + std::string(std::strerror(errno)));
    if (input >= 0) ::close(input);
    if (output >= 0) ::close(output);
    if (null >= 0) ::close(null);
    return StdioChannel{};
  }
  ::dup2(null, STDIN_FILENO);
  ::close(null);
  ::dup2(STDERR_FILENO, STDOUT_FILENO);
  return StdioChannel{input, output};
}

bool write_all(int fd, std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd, bytes.data(), bytes.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    bytes.remove_prefix(static_cast<size_t>(n));
  }
  return true;
}

}  // namespace yagi::lsp::protocol
