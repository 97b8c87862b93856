#pragma once

// Variables and lexical scope (spec 8.3). A frame (Activation) is opened by each action
// execution, procedure call and event occurrence and holds the parameters, a setting
// action's externals and the locals assigned in that body; binders (exists, all, pick,
// foreach) push their pattern's newly bound variables for their body only. Lookup is
// innermost binder, then the frame, then the globals: procedures are declared at top level,
// so that chain is exactly the lexical one — a callee never sees its caller's variables
// (conformance c15).
//
// The top-level activation has no locals: there `$x = v;` assigns the global.

#include <cstddef>
#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "yagi/runtime/value.hpp"
#include "yagi/source/source.hpp"

namespace yagi::runtime::engine {

using Globals = std::map<std::string, Value, std::less<>>;
/// Variables a pattern bound, in pattern order (names without `$`).
using Bindings = std::vector<std::pair<std::string, Value>>;

struct Activation {
  /// The declaration whose body runs (ProcDecl, ActionDecl or EventDecl); nullptr at top level.
  const void* owner = nullptr;
  std::map<std::string, Value, std::less<>> locals;
  Bindings binders;  // a stack: the innermost binder is at the back
  // For failure reports only; not part of a configuration's identity (two activations that
  // differ only in where they were called from behave identically from here on).
  std::string description;  // "proc inner()"
  SourceRange call_site;

  bool top_level() const { return owner == nullptr; }
  friend bool operator==(const Activation& a, const Activation& b) {
    return a.owner == b.owner && a.locals == b.locals && a.binders == b.binders;
  }
  size_t hash() const;
};

class Scope {
 public:
  Scope(Activation& activation, Globals& globals) : activation_(activation), globals_(globals) {}

  /// The value of `$name`, or nullptr when it is unbound.
  const Value* lookup(std::string_view name) const;
  /// `$name = value;`: a binder or local already holding the name is overwritten; otherwise
  /// a new local is made (at top level: the global).
  void assign(const std::string& name, Value value);

  void bind(const Bindings& bindings);
  void unbind(size_t count);

  Activation& activation() { return activation_; }
  Globals& globals() { return globals_; }

 private:
  Activation& activation_;
  Globals& globals_;
};

/// Pops binders when a binder's body is left, on every path (failures are exceptions).
class BinderGuard {
 public:
  BinderGuard(Scope& scope, const Bindings& bindings) : scope_(scope), count_(bindings.size()) {
    scope_.bind(bindings);
  }
  ~BinderGuard() { scope_.unbind(count_); }
  BinderGuard(const BinderGuard&) = delete;
  BinderGuard& operator=(const BinderGuard&) = delete;

 private:
  Scope& scope_;
  size_t count_;
};

/// `name("a", "b")`, as in failure messages and stack frames.
std::string describe_call(const std::string& name, const std::vector<Value>& arguments);

}  // namespace yagi::runtime::engine
