// yagi-lsp: the YAGI language server (JSON-RPC over stdio), or `--check FILE`.

#include <malloc.h>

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
  // Every change allocates buffers of the document's size (its text, the line index, the
  // diagnostics message). Above glibc's mmap threshold each would be fresh pages, faulted in
  // anew on every keystroke; from the heap they are reused.
  mallopt(M_MMAP_THRESHOLD, 64 << 20);
  mallopt(M_TRIM_THRESHOLD, 128 << 20);
  // Runs started from the editor must not touch the protocol's stdin and stdout.
  const yagi::lsp::protocol::StdioChannel channel = yagi::lsp::protocol::isolate_stdio();
  yagi::lsp::protocol::Dispatcher dispatcher([&channel](const std::string& message) {
    yagi::lsp::protocol::write_all(channel.output, yagi::lsp::protocol::frame(message));
  });
  yagi::lsp::Server server(dispatcher);
  return yagi::lsp::protocol::run_message_loop(channel.input, dispatcher);
}
