#pragma once

// The server's log: one line per message on stderr (stdout carries the protocol).

#include <string_view>

namespace yagi::lsp::protocol {

void log_line(std::string_view message);

}  // namespace yagi::lsp::protocol
