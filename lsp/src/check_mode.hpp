#pragma once

// `yagi-lsp --check FILE`: runs every implemented feature on FILE without a client and prints
// what each produces (JSON, positions in UTF-16), so the server's answers can be inspected
// from a shell.

#include <ostream>
#include <string>

namespace yagi::lsp {

/// Returns the exit status: 0, or 2 when FILE cannot be read.
int run_check(const std::string& path, std::ostream& out, std::ostream& err);

}  // namespace yagi::lsp
