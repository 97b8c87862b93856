#include "child_process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace yagi::runtime::backends {

namespace {

using namespace std::chrono_literals;

[[noreturn]] void fail_errno(const std::string& what, int error) {
  throw std::runtime_error("process: " + what + ": " + std::strerror(error));
}

/// poll() timeout in milliseconds until `deadline`, rounded up so we never spin.
int milliseconds_until(ChildProcess::Clock::time_point deadline) {
  const auto left = deadline - ChildProcess::Clock::now();
  if (left <= 0ms) return 0;
  const auto ms = std::chrono::ceil<std::chrono::milliseconds>(left).count();
  return ms > 1000000 ? 1000000 : static_cast<int>(ms);
}

/// Waits for `events` on `fd`; true when ready (or in an error/hang-up state worth acting on).
bool wait_for(int fd, short events, ChildProcess::Clock::time_point deadline) {
  while (true) {
    pollfd entry{fd, events, 0};
    const int ready = ::poll(&entry, 1, milliseconds_until(deadline));
    if (ready > 0) return true;
    if (ready == 0) return false;
    if (errno != EINTR) fail_errno("poll", errno);
  }
}

/// SIGPIPE is thread-directed for a write to a closed pipe: block it around the write, and
/// swallow the one the write raised, so the interpreter never dies of it and the process's
/// signal disposition stays untouched.
class SigpipeGuard {
 public:
  SigpipeGuard() {
    sigemptyset(&set_);
    sigaddset(&set_, SIGPIPE);
    sigset_t pending;
    sigpending(&pending);
    already_pending_ = sigismember(&pending, SIGPIPE) == 1;
    pthread_sigmask(SIG_BLOCK, &set_, &old_);
  }
  ~SigpipeGuard() {
    if (raised_ && !already_pending_) {
      const timespec no_wait{0, 0};
      sigtimedwait(&set_, nullptr, &no_wait);
    }
    pthread_sigmask(SIG_SETMASK, &old_, nullptr);
  }
  SigpipeGuard(const SigpipeGuard&) = delete;
  SigpipeGuard& operator=(const SigpipeGuard&) = delete;
  void raised() { raised_ = true; }

 private:
  sigset_t set_;
  sigset_t old_;
  bool already_pending_ = false;
  bool raised_ = false;
};

void close_fd(int& fd) {
  if (fd >= 0) ::close(fd);
  fd = -1;
}

}  // namespace

ChildProcess::ChildProcess(const std::string& command) {
  int input[2];   // parent writes [1], child reads [0] as stdin
  int output[2];  // child writes [1] as stdout, parent reads [0]
  if (::pipe2(input, O_CLOEXEC) != 0) fail_errno("pipe", errno);
  if (::pipe2(output, O_CLOEXEC) != 0) {
    const int error = errno;
    ::close(input[0]);
    ::close(input[1]);
    fail_errno("pipe", error);
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, input[0], STDIN_FILENO);
  posix_spawn_file_actions_adddup2(&actions, output[1], STDOUT_FILENO);
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  // Own process group: stop() can signal the shell and whatever it started, together.
  // Default signal handling and an empty mask: the child must not inherit ours.
  sigset_t defaults;
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGPIPE);
  sigaddset(&defaults, SIGTERM);
  sigaddset(&defaults, SIGINT);
  sigset_t empty;
  sigemptyset(&empty);
  posix_spawnattr_setsigdefault(&attributes, &defaults);
  posix_spawnattr_setsigmask(&attributes, &empty);
  posix_spawnattr_setpgroup(&attributes, 0);
  posix_spawnattr_setflags(
      &attributes,
      static_cast<short>(POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK));
  std::string shell = "/bin/sh";
  std::string dash_c = "-c";
  std::string command_copy = command;
  char* argv[] = {shell.data(), dash_c.data(), command_copy.data(), nullptr};
  const int error = posix_spawn(&pid_, "/bin/sh", &actions, &attributes, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  ::close(input[0]);
  ::close(output[1]);
  if (error != 0) {
    ::close(input[1]);
    ::close(output[0]);
    fail_errno("cannot start /bin/sh -c '" + command + "'", error);
  }
  to_child_ = input[1];
  from_child_ = output[0];
  // Non-blocking on our side: every wait goes through poll() with a deadline.
  ::fcntl(to_child_, F_SETFL, ::fcntl(to_child_, F_GETFL) | O_NONBLOCK);
  ::fcntl(from_child_, F_SETFL, ::fcntl(from_child_, F_GETFL) | O_NONBLOCK);
}

ChildProcess::~ChildProcess() { stop(500ms); }

ChildProcess::Io ChildProcess::write(std::string_view data, Clock::time_point deadline) {
  if (to_child_ < 0) return Io::kClosed;
  SigpipeGuard guard;
  while (!data.empty()) {
    const ssize_t written = ::write(to_child_, data.data(), data.size());
    if (written >= 0) {
      data.remove_prefix(static_cast<size_t>(written));
      continue;
    }
    if (errno == EINTR) continue;
    if (errno == EPIPE) {
      guard.raised();
      close_fd(to_child_);
      return Io::kClosed;
    }
    if (errno != EAGAIN) fail_errno("write to robot", errno);
    if (!wait_for(to_child_, POLLOUT, deadline)) return Io::kTimeout;
  }
  return Io::kOk;
}

ChildProcess::Io ChildProcess::read(std::string& buffer, Clock::time_point deadline) {
  if (from_child_ < 0) return Io::kClosed;
  while (true) {
    char chunk[65536];
    const ssize_t got = ::read(from_child_, chunk, sizeof chunk);
    if (got > 0) {
      buffer.append(chunk, static_cast<size_t>(got));
      return Io::kOk;
    }
    if (got == 0) {
      close_fd(from_child_);
      return Io::kClosed;
    }
    if (errno == EINTR) continue;
    if (errno != EAGAIN) fail_errno("read from robot", errno);
    if (!wait_for(from_child_, POLLIN, deadline)) return Io::kTimeout;
  }
}

bool ChildProcess::exited() {
  if (exited_) return true;
  while (true) {
    siginfo_t info{};
    if (::waitid(P_PID, static_cast<id_t>(pid_), &info, WEXITED | WNOHANG | WNOWAIT) == 0) {
      if (info.si_pid == 0) return false;
      exited_ = true;
      exit_code_ = info.si_code;
      exit_status_ = info.si_status;
      return true;
    }
    if (errno == EINTR) continue;
    // ECHILD: reaped behind our back (SIGCHLD set to SIG_IGN); it is gone, and so is the
    // guarantee about its group id, so stop() must not signal the group any more.
    exited_ = true;
    reaped_ = true;
    exit_code_ = 0;
    return true;
  }
}

void ChildProcess::wait_for_exit(std::chrono::milliseconds wait) {
  const auto deadline = Clock::now() + wait;
  while (!exited() && Clock::now() < deadline) std::this_thread::sleep_for(5ms);
}

std::string ChildProcess::status(std::chrono::milliseconds wait) {
  wait_for_exit(wait);
  if (!exited_) return "still running";
  switch (exit_code_) {
    case CLD_EXITED:
      return "exit status " + std::to_string(exit_status_);
    case CLD_KILLED:
    case CLD_DUMPED:
      return "killed by signal " + std::to_string(exit_status_);
    default:
      return "ended";
  }
}

void ChildProcess::stop(std::chrono::milliseconds grace) {
  close_fd(to_child_);
  if (pid_ > 0 && !reaped_) {
    wait_for_exit(grace);
    if (!exited_) {
      ::kill(-pid_, SIGTERM);
      wait_for_exit(500ms);
    }
    if (!reaped_) {
      // Also after a clean exit: whatever the robot left running in its group (a shell's
      // child that ignored SIGTERM, a forgotten background job) must not outlive us.
      ::kill(-pid_, SIGKILL);
      while (::waitpid(pid_, nullptr, 0) < 0 && errno == EINTR) {
      }
      reaped_ = true;
    }
  }
  close_fd(from_child_);
}

}  // namespace yagi::runtime::backends
