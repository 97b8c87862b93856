// yagi-lsp: the YAGI language server (JSON-RPC over stdio), or `--check FILE`.

#include <cstdio>
#include <iostream>
#include <string>

#include "check_mode.hpp"
#include "protocol/dispatcher.hpp"
#include "protocol/framing.hpp"
#include "protocol/message_loop.hpp"
#include "protocol/stdio.hpp"
#include "server.hpp"

int main(int argc, char** argv) {
  const std::string usage = "usage: yagi-lsp [--stdio] | yagi-lsp --check FILE\n";
  if (argc == 3 && std::string(argv[1]) == "--check") {
    return yagi::lsp::run_check(argv[2], std::cout, std::cerr);
  }
  if (argc > 2 || (argc == 2 && std::string(argv[1]) != "--stdio")) {
    std::cerr << usage;
    return 2;
  }
  // Runs started from the editor must not touch the protocol's stdin and stdout.
  const yagi::lsp::protocol::StdioChannel channel = yagi::lsp::protocol::isolate_stdio();
  yagi::lsp::protocol::Dispatcher dispatcher([&channel](const nlohmann::json& message) {
    // Text from files that are not UTF-8 (an include on disk) becomes U+FFFD: JSON cannot
    // carry it, and dump() would throw.
    yagi::lsp::protocol::write_all(channel.output,
                                   yagi::lsp::protocol::frame(message.dump(
                                       -1, ' ', false, nlohmann::json::error_handler_t::replace)));
  });
  yagi::lsp::Server server(dispatcher);
  return yagi::lsp::protocol::run_message_loop(channel.input, dispatcher);
}
