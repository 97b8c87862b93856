#pragma once

// The fuzz targets (docs/reliability.md), each a plain function over one input. libFuzzer
// calls them through entry.cpp (the -DYAGI_FUZZ=ON build); the normal build's CTest suite
// (regressions_test.cpp) calls them over the committed crash inputs and the seeds.
//
// A target returns normally when the input was handled correctly and throws Violation when an
// invariant fails (the formatter is not idempotent, an incremental tree differs from a full
// parse, ...). Any other exception escaping a target is a finding too: every API it drives
// promises not to throw for bad input.

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace yagi::fuzz {

struct Violation : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Throws Violation(`what`) unless `condition`.
void require(bool condition, const std::string& what);

/// Source text -> parse, lower, check, lint, format (idempotence and AST preservation when the
/// text has no syntax errors), range formatting.
void run_source(const uint8_t* data, size_t size);

/// An initial text and a sequence of edits -> the language server's documents (after every
/// edit the incremental tree equals a full parse of the new text), then their analysis.
void run_edits(const uint8_t* data, size_t size);

/// Raw bytes -> the JSON-RPC frame reader and the dispatcher with the YAGI server registered;
/// or (odd first byte) a scripted client session with requests at positions from the bytes.
void run_jsonrpc(const uint8_t* data, size_t size);

/// Source text -> check, then run with small limits against the sim backend.
void run_interpreter(const uint8_t* data, size_t size);

}  // namespace yagi::fuzz
