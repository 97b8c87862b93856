// The libFuzzer entry point of one target (-DYAGI_FUZZ=ON): YAGI_FUZZ_TARGET names the
// function of targets.hpp. A violated invariant or an escaping exception is reported and
// aborts, which libFuzzer records as a crash with its input.

#include <cstdio>
#include <cstdlib>
#include <exception>

#include "targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    yagi::fuzz::YAGI_FUZZ_TARGET(data, size);
  } catch (const yagi::fuzz::Violation& violation) {
    std::fprintf(stderr, "fuzz: invariant violated: %s\n", violation.what());
    std::abort();
  } catch (const std::exception& error) {
    std::fprintf(stderr, "fuzz: exception escaped: %s\n", error.what());
    std::abort();
  }
  return 0;
}
