#pragma once

// The one way a transition fails (spec 8.4: false precondition, false test, empty pick, domain
// error, failed search, system-interface error, unbound variable). Failures are exceptions
// inside the engine because they propagate outward through every enclosing statement,
// procedure and action; the online driver turns them into an Outcome, and the planner turns
// them into a pruned branch.

#include <exception>
#include <string>
#include <utility>
#include <vector>

#include "yagi/runtime/interpreter.hpp"
#include "yagi/source/source.hpp"

namespace yagi::runtime::engine {

class ExecError : public std::exception {
 public:
  ExecError(std::string message, SourceRange range, bool abort_search = false)
      : message_(std::move(message)), range_(range), abort_search_(abort_search) {}

  const char* what() const noexcept override { return message_.c_str(); }
  const std::string& message() const { return message_; }
  const SourceRange& range() const { return range_; }
  /// Not a failed branch but the end of the whole search: a setting action reached while
  /// planning, or a planning limit.
  bool abort_search() const { return abort_search_; }

  /// Frames the failure passed through inside the engine (actions), innermost first; the
  /// driver appends the procedure frames of the configuration.
  std::vector<StackFrame>& stack() { return stack_; }
  const std::vector<StackFrame>& stack() const { return stack_; }

 private:
  std::string message_;
  SourceRange range_;
  bool abort_search_ = false;
  std::vector<StackFrame> stack_;
};

[[noreturn]] inline void fail(std::string message, const SourceRange& range) {
  throw ExecError(std::move(message), range);
}

}  // namespace yagi::runtime::engine
