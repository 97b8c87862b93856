#pragma once

// Inspecting a program's state without running it (the language server's hover values,
// `yagi.state` and `yagi.evaluate`): the initial state — what the top-level initialisation
// leaves in the relations, computed without executing any action, procedure, search or
// signal — and the value of a formula, set or value expression in a given state, with the
// witnessing bindings of a formula's existentially bound variables.

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "yagi/ast/ast.hpp"
#include "yagi/frontend/program.hpp"
#include "yagi/runtime/interpreter.hpp"
#include "yagi/runtime/state.hpp"
#include "yagi/sema/model.hpp"

namespace yagi::runtime {

/// Global variables by name (without `$`), as Interpreter::globals().
using GlobalValues = std::map<std::string, Value, std::less<>>;

/// A state to inspect: the relations (laid out in the program's declaration order, as in
/// Interpreter::state()) and the global variables.
struct Snapshot {
  State state;
  GlobalValues globals;
};

struct InitialStateOptions {
  uint64_t max_steps = 100000;   // online steps of the initialisation (a pure `while` loop)
  double timeout_seconds = 2.0;  // 0 = none
};

/// The state after the top-level initialisation (docs/decisions.md, "The initial state"):
/// the longest prefix of top-level statements that neither call an action or procedure nor
/// contain `search`, `pick` or `choose`, run in order; the first statement that does ends the
/// initialisation, and nothing after it runs.
struct InitialState {
  Snapshot snapshot;
  size_t statements_run = 0;  // top-level statements executed
  /// The first top-level statement not run because it acts or chooses, and why
  /// ("calls an action or procedure", "contains a search", ...).
  std::optional<SourceRange> stopped_at;
  std::string stop_reason;
  /// An initialisation statement failed (a false test, a domain error, a step limit): the
  /// snapshot is the state before it.
  std::optional<Failure> failure;
};

/// `program` and `model` must be free of errors, like for Interpreter.
InitialState initial_state(const frontend::Program& program, const sema::SemanticModel& model,
                           const InitialStateOptions& options = {});

/// Why a top-level statement ends the initialisation, or "" when it is part of it.
std::string acting_reason(const ast::Statement& statement);

/// An evaluation that cannot give a value (an unbound variable, `_` as a value, an
/// undeclared relation, comparing a value with a set).
class EvaluationError : public std::runtime_error {
 public:
  EvaluationError(const std::string& message, SourceRange range)
      : std::runtime_error(message), range_(range) {}
  const SourceRange& range() const { return range_; }

 private:
  SourceRange range_;
};

/// One way a formula is true: its existentially bound variables (with `$`, in the order they
/// are bound) and their values.
using Witness = std::vector<std::pair<std::string, Value>>;

struct FormulaValue {
  bool value = false;
  /// When true: the bindings of the variables bound by `exists` and by membership patterns
  /// (`<$x, "a"> in f`) in positive positions — not under `not`, `all` or `implies`, and for
  /// `or` those of the first true side — one witness per matching tuple, in ascending tuple
  /// order. Empty when the formula binds no variable, or when it is false.
  std::vector<Witness> witnesses;
  bool more_witnesses = false;  // there were more than the limit asked for
};

/// Evaluates expressions of one program (whose relation layout the snapshots follow).
/// Relations and globals are looked up by name, so the expressions may come from another
/// parse (an expression typed by the user) as long as the names are the program's.
class Inspector {
 public:
  /// `program` and `model` must outlive the inspector.
  Inspector(const frontend::Program& program, const sema::SemanticModel& model);
  ~Inspector();
  Inspector(const Inspector&) = delete;
  Inspector& operator=(const Inspector&) = delete;

  /// The relations in declaration order (the layout of a Snapshot's state).
  const std::vector<RelationSchema>& relations() const { return relations_; }
  /// The index of a relation by name.
  std::optional<RelationIndex> relation(const std::string& name) const;

  /// A state for this program from relation contents by name (e.g. the final state of a run
  /// of an earlier version of the program): relations it lacks, and tuples of the wrong
  /// arity, are left out.
  State state_from(const std::map<std::string, TupleSet>& relations) const;

  /// Throws EvaluationError. Free variables are the snapshot's globals; a variable in a
  /// pattern that is not a global is bound by the pattern.
  FormulaValue formula(const Snapshot& snapshot, const ast::Formula& formula,
                       size_t max_witnesses = 20) const;
  TupleSet set(const Snapshot& snapshot, const ast::SetExpr& set) const;
  Value value(const Snapshot& snapshot, const ast::ValueExpr& value) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::vector<RelationSchema> relations_;
};

/// The variables of `formula` (names without `$`) that a construct around it binds: the
/// parameters, externals and locals of the enclosing declaration, and the variables of an
/// enclosing `exists`, `all`, `pick` or `foreach`. A formula that has any cannot be evaluated
/// on its own. Globals and variables bound inside the formula are not listed.
std::vector<std::string> enclosing_variables(const sema::SemanticModel& model,
                                             const ast::Formula& formula);

}  // namespace yagi::runtime
