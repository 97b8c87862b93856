#pragma once

// The protocol's own copies of stdin and stdout. isolate_stdio() moves the channel to new
// descriptors (close-on-exec, so child processes do not inherit them), then points fd 0 at
// /dev/null and fd 1 at stderr: whatever else runs in the process — an interpreter backend
// reading std::cin, a plug-in printing, a child process inheriting fds 0 and 1 — can neither
// read the client's messages nor corrupt the stream of answers.

#include <string_view>

namespace yagi::lsp::protocol {

struct StdioChannel {
  int input = 0;
  int output = 1;
};

/// Falls back to fds 0 and 1 (and logs why) when the descriptors cannot be duplicated.
StdioChannel isolate_stdio();

/// Writes all of `bytes` to `fd` (retrying on EINTR and short writes); false on error.
bool write_all(int fd, std::string_view bytes);

}  // namespace yagi::lsp::protocol
