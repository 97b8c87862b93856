#pragma once

// Values, sets and formulas (spec 6, 7) evaluated against one state and one scope, and the
// single matching rule shared by membership, exists, all, pick and foreach: constants and
// bound variables must equal, `_` matches anything, unbound variables bind, and a variable
// occurring twice must match equal elements.

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "frames.hpp"
#include "program_info.hpp"
#include "yagi/ast/ast.hpp"
#include "yagi/runtime/state.hpp"

namespace yagi::runtime::engine {

/// A set expression's value: a view of a relation in the state (no copy for the common
/// `<$x> in at`) or a set of its own.
class SetValue {
 public:
  static SetValue view(const TupleSet& tuples) {
    SetValue v;
    v.view_ = &tuples;
    return v;
  }
  static SetValue own(TupleSet tuples) {
    SetValue v;
    v.owned_ = std::move(tuples);
    return v;
  }

  const TupleSet& get() const { return view_ != nullptr ? *view_ : owned_; }
  /// The tuples as a set of their own (copies a viewed relation).
  TupleSet take() && { return view_ != nullptr ? *view_ : std::move(owned_); }

 private:
  const TupleSet* view_ = nullptr;
  TupleSet owned_;
};

/// A tuple pattern with its variables resolved against a scope at the moment the binder is
/// evaluated: a bound variable is a constant from then on.
class Pattern {
 public:
  Pattern(const ast::Tuple& tuple, const Scope& scope);

  /// Whether `tuple` matches; on a match `out` holds the newly bound variables in order.
  bool matches(const Tuple& tuple, Bindings& out) const {
    if (!matches(tuple)) return false;
    bind(tuple, out);
    return true;
  }
  /// Whether `tuple` matches, without building bindings (no allocation on a mismatch).
  bool matches(const Tuple& tuple) const;
  /// The bindings a matching `tuple` makes.
  void bind(const Tuple& tuple, Bindings& out) const;

  /// Calls `visit(tuple, bindings)` for every matching tuple of `set` in ascending tuple
  /// order, until `visit` returns false. A leading run of constants narrows the scan to the
  /// tuples with that prefix (sets are sorted element-wise, so those are contiguous).
  template <typename Visit>
  void for_each_match(const TupleSet& set, Visit&& visit) const {
    Bindings bindings;
    if (prefix_.size() == elements_.size()) {  // nothing to bind: one lookup
      const auto it = set.find(prefix_);
      if (it != set.end()) visit(*it, bindings);
      return;
    }
    for (auto it = prefix_.empty() ? set.begin() : set.lower_bound(prefix_); it != set.end();
         ++it) {
      if (!has_prefix(*it)) break;
      if (matches(*it, bindings) && !visit(*it, bindings)) return;
    }
  }

  /// Every match, in ascending order, with its bindings.
  std::vector<std::pair<Tuple, Bindings>> all_matches(const TupleSet& set) const;

 private:
  enum class Kind { kConstant, kAny, kBind, kSame };
  struct Element {
    Kind kind = Kind::kAny;
    Value value;      // kConstant
    size_t slot = 0;  // kBind: the slot it fills; kSame: the element that bound the slot
  };

  bool has_prefix(const Tuple& tuple) const;

  std::vector<Element> elements_;
  std::vector<std::string> slots_;     // the variable name bound in each slot
  std::vector<size_t> slot_elements_;  // the element position that binds each slot
  Tuple prefix_;                       // the values of the leading constants
};

class Evaluator {
 public:
  Evaluator(const ProgramInfo& info, const State& state, Scope& scope)
      : info_(info), state_(state), scope_(scope) {}

  Value value(const ast::ValueExpr& expr) const;
  /// `target`: the relation assigned, when this is the right side of a fluent assignment; a
  /// `_` in a literal then stands for every value of that column's domain.
  SetValue set(const ast::SetExpr& expr, const RelationInfo* target = nullptr) const;
  bool formula(const ast::Formula& formula);

 private:
  Value atom(const ast::Atom& atom) const;
  void add_literal_tuple(const ast::Tuple& tuple, const RelationInfo* target, TupleSet& out) const;
  bool compare(const ast::Formula& formula);
  bool quantifier(const ast::Formula& formula);

  const ProgramInfo& info_;
  const State& state_;
  Scope& scope_;
};

/// Message for a tuple that does not fit a relation's arity, shared with the domain check.
std::string arity_message(const Tuple& tuple, const RelationInfo& relation);

}  // namespace yagi::runtime::engine
