// yagi-lsp: the YAGI language server (JSON-RPC over stdio), or `--check FILE`.

#include <cstdio>
#include <iostream>
#include <mutex>
#include <string>

#include "check_mode.hpp"
#include "protocol/dispatcher.hpp"
#include "protocol/framing.hpp"
#include "protocol/message_loop.hpp"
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
  std::mutex output;  // the workspace scan thread notifies too
  yagi::lsp::protocol::Dispatcher dispatcher([&output](const nlohmann::json& message) {
    const std::string framed = yagi::lsp::protocol::frame(
        message.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
    const std::lock_guard<std::mutex> lock(output);
    std::fwrite(framed.data(), 1, framed.size(), stdout);
    std::fflush(stdout);
  });
  yagi::lsp::Server server(dispatcher);
  return yagi::lsp::protocol::run_message_loop(0, dispatcher);
}
