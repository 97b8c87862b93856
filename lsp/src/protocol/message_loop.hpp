#pragma once

// The server's main loop: reads framed messages from a file descriptor, hands them to the
// dispatcher one turn at a time, and logs any turn over 50 ms. Before each turn it takes in
// every message already waiting, so a `$/cancelRequest` sent right behind a request cancels it.

#include "protocol/dispatcher.hpp"

namespace yagi::lsp::protocol {

/// Runs until `exit` or end of input; returns the process exit code (0 only after shutdown
/// and exit).
int run_message_loop(int input_fd, Dispatcher& dispatcher);

}  // namespace yagi::lsp::protocol
