#include "yagi/runtime/inspect.hpp"

#include <set>
#include <variant>

#include "evaluator.hpp"
#include "exec_error.hpp"
#include "online.hpp"

namespace yagi::runtime {

namespace {

// ------------------------------------------------------------------ the initial state

/// Reached only if the initialisation executed an action, which acting_reason() rules out.
class NoRobot final : public SystemInterface {
 public:
  SignalResult execute(const SignalRequest&) override {
    SignalResult result;
    result.ok = false;
    result.error = "no signal is sent while computing the initial state";
    return result;
  }
  std::vector<ExogenousEvent> poll_events(uint64_t) override { return {}; }
};

std::string block_reason(const ast::Block& block);

std::string statement_reason(const ast::Statement& s) {
  using K = ast::Statement::Kind;
  switch (s.kind) {
    case K::kCall:
      return "calls an action or procedure";
    case K::kSearch:
      return "contains a search";
    case K::kPick:
      return "contains a pick";
    case K::kChoose:
      return "contains a choose";
    case K::kIf: {
      std::string reason = block_reason(s.body);
      if (reason.empty() && s.else_body) reason = block_reason(*s.else_body);
      return reason;
    }
    case K::kWhile:
    case K::kForeach:
      return block_reason(s.body);
    case K::kFluentAssign:
    case K::kVariableAssign:
    case K::kQuery:
    case K::kTest:
    case K::kEmpty:
      return "";
  }
  return "";
}

std::string block_reason(const ast::Block& block) {
  for (const ast::Statement& s : block.statements) {
    std::string reason = statement_reason(s);
    if (!reason.empty()) return reason;
  }
  return "";
}

// ------------------------------------------------------------------ witnesses

using engine::BinderGuard;
using engine::Bindings;
using engine::Evaluator;
using engine::Pattern;
using engine::Scope;

/// Appends to `out` the witnesses of a true formula, at most `limit` in all; returns the
/// formula's value. `more` is set when witnesses were left out.
class WitnessFinder {
 public:
  WitnessFinder(const engine::ProgramInfo& info, const State& state, Scope& scope, size_t limit)
      : info_(info), state_(state), scope_(scope), limit_(limit) {}

  bool more = false;

  bool find(const ast::Formula& f, std::vector<Bindings>& out) {
    using K = ast::Formula::Kind;
    switch (f.kind) {
      case K::kMembership:
        return pattern(f, nullptr, out);
      case K::kExists:
        return pattern(f, f.left.get(), out);
      case K::kAnd: {
        std::vector<Bindings> left;
        if (!find(*f.left, left)) return false;
        std::vector<Bindings> right;
        if (!find(*f.right, right)) return false;
        // Each side binds on its own (a binder binds for its body only): every combination.
        for (const Bindings& l : left) {
          for (const Bindings& r : right) {
            if (!room(out)) return true;
            out.push_back(merged(l, r));
          }
        }
        return true;
      }
      case K::kOr: {
        std::vector<Bindings> side;
        if (find(*f.left, side) || find(*f.right, side)) {
          append(side, out);
          return true;
        }
        return false;
      }
      default: {  // not, implies, all, comparisons, constants: no witnesses of their own
        Evaluator evaluator(info_, state_, scope_);
        if (!evaluator.formula(f)) return false;
        if (room(out)) out.emplace_back();
        return true;
      }
    }
  }

 private:
  static bool bound(const Bindings& bindings, const std::string& name) {
    for (const auto& binding : bindings) {
      if (binding.first == name) return true;
    }
    return false;
  }

  /// `first` with the bindings of `second` for variables `first` does not bind.
  static Bindings merged(Bindings first, const Bindings& second) {
    for (const auto& binding : second) {
      if (!bound(first, binding.first)) first.push_back(binding);
    }
    return first;
  }

  bool room(const std::vector<Bindings>& out) {
    if (out.size() < limit_) return true;
    more = true;
    return false;
  }

  void append(const std::vector<Bindings>& from, std::vector<Bindings>& out) {
    for (const Bindings& b : from) {
      if (!room(out)) return;
      out.push_back(b);
    }
  }

  /// Membership (`such` null) and exists: one witness per matching tuple (for which `such`
  /// holds), combined with the witnesses of `such`.
  bool pattern(const ast::Formula& f, const ast::Formula* such, std::vector<Bindings>& out) {
    const Evaluator evaluator(info_, state_, scope_);
    const engine::SetValue source = evaluator.set(*f.source);
    const Pattern p(f.pattern, scope_);
    bool holds = false;
    p.for_each_match(source.get(), [&](const Tuple&, const Bindings& bindings) {
      std::vector<Bindings> inner;
      if (such != nullptr) {
        BinderGuard guard(scope_, bindings);
        if (!find(*such, inner)) return true;
      } else {
        inner.emplace_back();
      }
      holds = true;
      if (bindings.empty() && such == nullptr) {  // nothing to bind: the first match decides
        if (room(out)) out.emplace_back();
        return false;
      }
      for (const Bindings& nested : inner) {
        if (!room(out)) return false;
        out.push_back(merged(bindings, nested));
      }
      return true;
    });
    return holds;
  }

  const engine::ProgramInfo& info_;
  const State& state_;
  Scope& scope_;
  size_t limit_;
};

[[noreturn]] void rethrow(const engine::ExecError& error) {
  throw EvaluationError(error.message(), error.range());
}

// ------------------------------------------------------------------ enclosing variables

void atoms_of(const ast::Tuple& tuple, std::vector<const ast::Atom*>& out) {
  for (const ast::Atom& atom : tuple.elements) out.push_back(&atom);
}

void atoms_of(const ast::ValueExpr& value, std::vector<const ast::Atom*>& out) {
  for (const ast::Atom& atom : value.parts) out.push_back(&atom);
}

void atoms_of(const ast::SetExpr& set, std::vector<const ast::Atom*>& out) {
  for (const ast::Tuple& tuple : set.tuples) atoms_of(tuple, out);
  if (set.left) atoms_of(*set.left, out);
  if (set.right) atoms_of(*set.right, out);
}

void atoms_of(const ast::Formula& f, std::vector<const ast::Atom*>& out) {
  atoms_of(f.pattern, out);
  if (f.source) atoms_of(*f.source, out);
  for (const ast::Operand* operand : {&f.lhs, &f.rhs}) {
    if (operand->value) atoms_of(*operand->value, out);
    if (operand->set) atoms_of(*operand->set, out);
  }
  if (f.left) atoms_of(*f.left, out);
  if (f.right) atoms_of(*f.right, out);
}

}  // namespace

std::string acting_reason(const ast::Statement& statement) { return statement_reason(statement); }

InitialState initial_state(const frontend::Program& program, const sema::SemanticModel& model,
                           const InitialStateOptions& options) {
  InitialState result;
  size_t end = 0;
  for (; end < program.items.size(); ++end) {
    const auto* statement = std::get_if<ast::Statement>(&program.items[end]->node);
    if (statement == nullptr) continue;
    std::string reason = statement_reason(*statement);
    if (!reason.empty()) {
      result.stopped_at = statement->range;
      result.stop_reason = std::move(reason);
      break;
    }
    ++result.statements_run;
  }
  NoRobot robot;
  RunOptions run;
  run.choice = ChoiceMode::kFirst;
  run.max_steps = options.max_steps;
  run.timeout_seconds = options.timeout_seconds;
  run.warning = [](const std::string&) {};
  engine::OnlineDriver driver(program, model, robot, std::move(run));
  Outcome outcome = driver.run_prefix(end);
  if (!outcome.ok) result.failure = std::move(outcome.failure);
  result.snapshot.state = driver.state();
  result.snapshot.globals = driver.globals();
  return result;
}

struct Inspector::Impl {
  engine::ProgramInfo info;
  Impl(const frontend::Program& program, const sema::SemanticModel& model) : info(program, model) {}
};

Inspector::Inspector(const frontend::Program& program, const sema::SemanticModel& model)
    : impl_(std::make_unique<Impl>(program, model)), relations_(impl_->info.schema()) {}

Inspector::~Inspector() = default;

std::optional<RelationIndex> Inspector::relation(const std::string& name) const {
  const engine::RelationInfo* info = impl_->info.find_relation(name);
  if (info == nullptr) return std::nullopt;
  return info->index;
}

State Inspector::state_from(const std::map<std::string, TupleSet>& relations) const {
  State state(relations_.size());
  for (const auto& [name, tuples] : relations) {
    const engine::RelationInfo* info = impl_->info.find_relation(name);
    if (info == nullptr) continue;
    TupleSet kept;
    for (const Tuple& tuple : tuples) {
      if (tuple.size() == info->arity()) kept.insert(tuple);
    }
    state.set(info->index, std::move(kept));
  }
  return state;
}

FormulaValue Inspector::formula(const Snapshot& snapshot, const ast::Formula& formula,
                                size_t max_witnesses) const {
  engine::Activation top;
  engine::Globals globals(snapshot.globals.begin(), snapshot.globals.end());
  Scope scope(top, globals);
  FormulaValue result;
  try {
    WitnessFinder finder(impl_->info, snapshot.state, scope, max_witnesses);
    std::vector<Bindings> found;
    result.value = finder.find(formula, found);
    result.more_witnesses = finder.more;
    if (result.value) {
      for (const Bindings& bindings : found) {
        if (bindings.empty()) continue;
        Witness witness;
        for (const auto& [name, value] : bindings) witness.emplace_back("$" + name, value);
        result.witnesses.push_back(std::move(witness));
      }
    }
  } catch (const engine::ExecError& error) {
    rethrow(error);
  }
  return result;
}

TupleSet Inspector::set(const Snapshot& snapshot, const ast::SetExpr& set) const {
  engine::Activation top;
  engine::Globals globals(snapshot.globals.begin(), snapshot.globals.end());
  Scope scope(top, globals);
  try {
    const Evaluator evaluator(impl_->info, snapshot.state, scope);
    return evaluator.set(set).take();
  } catch (const engine::ExecError& error) {
    rethrow(error);
  }
}

Value Inspector::value(const Snapshot& snapshot, const ast::ValueExpr& value) const {
  engine::Activation top;
  engine::Globals globals(snapshot.globals.begin(), snapshot.globals.end());
  Scope scope(top, globals);
  try {
    const Evaluator evaluator(impl_->info, snapshot.state, scope);
    return evaluator.value(value);
  } catch (const engine::ExecError& error) {
    rethrow(error);
  }
}

std::vector<std::string> enclosing_variables(const sema::SemanticModel& model,
                                             const ast::Formula& formula) {
  std::vector<const ast::Atom*> atoms;
  atoms_of(formula, atoms);
  std::set<ast::NodeId> inside;
  for (const ast::Atom* atom : atoms) inside.insert(atom->id);
  std::vector<std::string> out;
  std::set<std::string> seen;
  for (const ast::Atom* atom : atoms) {
    if (atom->kind != ast::Atom::Kind::kVariable) continue;
    const sema::Symbol* symbol = model.resolve(atom->id);
    if (symbol == nullptr) continue;
    bool enclosing = false;
    switch (symbol->kind) {
      case sema::SymbolKind::kParameter:
      case sema::SymbolKind::kExternal:
      case sema::SymbolKind::kLocal:
        enclosing = true;
        break;
      case sema::SymbolKind::kBinder:
        enclosing = inside.count(symbol->declaration) == 0;
        break;
      default:
        break;
    }
    if (enclosing && seen.insert(atom->text).second) out.push_back(atom->text);
  }
  return out;
}

}  // namespace yagi::runtime
