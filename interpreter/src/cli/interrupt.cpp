#include "interrupt.hpp"

#include <unistd.h>

#include <csignal>

namespace yagi::cli {

namespace {

std::atomic<bool> g_interrupted{false};
volatile std::sig_atomic_t g_end_line = 0;  // stderr is a terminal: end the echoed `^C` line

extern "C" void on_interrupt(int) {
  g_interrupted.store(true);
  if (g_end_line != 0) {
    [[maybe_unused]] const ssize_t written = write(STDERR_FILENO, "\n", 1);  // signal-safe
  }
}

}  // namespace

std::atomic<bool>& interrupted() { return g_interrupted; }

InterruptGuard::InterruptGuard() {
  g_interrupted.store(false);
  g_end_line = isatty(STDERR_FILENO) != 0 ? 1 : 0;
  previous_int_ = std::signal(SIGINT, on_interrupt);
  previous_term_ = std::signal(SIGTERM, on_interrupt);
}

InterruptGuard::~InterruptGuard() {
  std::signal(SIGINT, previous_int_);
  std::signal(SIGTERM, previous_term_);
}

}  // namespace yagi::cli
