#include "machine.hpp"

#include "effects.hpp"
#include "evaluator.hpp"
#include "exec_error.hpp"
#include "format.hpp"
#include "hashing.hpp"

namespace yagi::runtime::engine {

// ------------------------------------------------------------------ configurations

Kont Kont::statements(const ast::Block& block) {
  Kont k;
  k.next = block.statements.data();
  k.end = block.statements.data() + block.statements.size();
  return k;
}

Kont Kont::statement(const ast::Statement& statement) {
  Kont k;
  k.next = &statement;
  k.end = &statement + 1;
  return k;
}

bool operator==(const Kont& a, const Kont& b) {
  if (a.kind != b.kind || a.next != b.next || a.end != b.end || a.count != b.count ||
      a.invocation != b.invocation) {
    return false;
  }
  if (a.run == b.run) return true;
  return a.run && b.run && a.run->hash == b.run->hash && a.run->iterations == b.run->iterations;
}

size_t Kont::hash() const {
  size_t h = static_cast<size_t>(kind);
  h = hash_combine(h, std::hash<const void*>()(next));
  h = hash_combine(h, std::hash<const void*>()(end));
  h = hash_combine(h, count);
  if (run) h = hash_combine(h, run->hash);
  if (invocation) h = hash_combine(h, std::hash<const void*>()(invocation.get()));
  return h;
}

size_t Config::hash() const {
  size_t h = state.hash();
  for (const auto& [name, value] : globals) h = hash_combine(hash_combine(h, name), value);
  for (const Activation& activation : activations) h = hash_combine(h, activation.hash());
  for (const Kont& k : kont) h = hash_combine(h, k.hash());
  return h;
}

// ------------------------------------------------------------------ transitions

namespace {

class Machine {
 public:
  Machine(const ProgramInfo& info, Config& config, Chooser& chooser, World* world, ChangeLog* log)
      : info_(info), c_(config), chooser_(chooser), world_(world), log_(log) {}

  Transition run() {
    Kont& top = c_.kont.back();
    switch (top.kind) {
      case Kont::Kind::kStatements: {
        const ast::Statement* s = top.next;
        if (s + 1 == top.end) {
          c_.kont.pop_back();  // a finished block leaves nothing behind (loops then repeat)
        } else {
          ++top.next;
        }
        statement(*s);
        break;
      }
      case Kont::Kind::kForeach:
        foreach_next();
        break;
      case Kont::Kind::kPopBinders: {
        const size_t count = top.count;
        c_.kont.pop_back();
        scope().unbind(count);
        break;
      }
      case Kont::Kind::kReturn:
        c_.kont.pop_back();
        c_.activations.pop_back();
        break;
      case Kont::Kind::kEndPlan: {
        const SourceRange at = top.next->range;
        c_.kont.pop_back();
        if (world_ != nullptr) world_->end_search(at);
        break;
      }
      case Kont::Kind::kInvoke: {
        const std::shared_ptr<const Invocation> call = top.invocation;
        c_.kont.pop_back();
        if (call->action != nullptr) {
          perform_action(*call->action, call->arguments, call->site);
        } else {
          enter_procedure(*call->procedure, call->arguments, call->site);
        }
        break;
      }
    }
    return transition_;
  }

 private:
  Scope scope() { return Scope(c_.activations.back(), c_.globals); }

  void push_block(const ast::Block& block) {
    if (!block.statements.empty()) c_.kont.push_back(Kont::statements(block));
  }

  void begin_step(const SourceRange& at) {
    transition_.step = true;
    if (world_ != nullptr) step_number_ = world_->begin_step(at);
  }

  bool condition(const ast::Formula& formula) {
    begin_step(formula.range);
    Scope s = scope();
    Evaluator evaluator(info_, c_.state, s);
    return evaluator.formula(formula);
  }

  void statement(const ast::Statement& s) {
    using K = ast::Statement::Kind;
    switch (s.kind) {
      case K::kCall:
        call(s);
        return;
      case K::kFluentAssign: {
        begin_step(s.range);
        Scope sc = scope();
        assign_relation(info_, s, c_.state, sc, log_);
        return;
      }
      case K::kVariableAssign: {
        begin_step(s.range);
        Scope sc = scope();
        const Evaluator evaluator(info_, c_.state, sc);
        Value value = evaluator.value(*s.value);
        sc.assign(s.variable.name, std::move(value));
        return;
      }
      case K::kQuery:
        query(s);
        return;
      case K::kTest:
        if (!condition(*s.condition)) {
          fail(std::string(chooser_.replaying() ? kDeviated : "") +
                   "test is false: " + source_text(info_, s.condition->range),
               s.condition->range);
        }
        return;
      case K::kIf:
        if (condition(*s.condition)) {
          push_block(s.body);
        } else if (s.else_body) {
          push_block(*s.else_body);
        }
        return;
      case K::kWhile:
        if (condition(*s.condition)) {
          c_.kont.push_back(Kont::statement(s));  // decide again after the body
          push_block(s.body);
        }
        return;
      case K::kForeach:
        foreach_start(s);
        return;
      case K::kPick:
        pick(s);
        return;
      case K::kChoose: {
        const size_t branch = chooser_.branch(s, s.branches.size());
        push_block(s.branches.at(branch));
        return;
      }
      case K::kSearch:
        // While planning, and while executing a plan, a nested search is part of the plan.
        if (world_ == nullptr || chooser_.replaying()) {
          push_block(s.body);
        } else {
          world_->begin_search(c_, s);
        }
        return;
      case K::kEmpty:
        return;
    }
  }

  void query(const ast::Statement& s) {
    if (world_ == nullptr) return;  // planning does not act, and printing is acting
    std::ostream* out = world_->output();
    if (out == nullptr) return;
    const RelationInfo& relation = info_.relation(s.name);
    *out << format_relation(relation.name(), c_.state.relation(relation.index)) << '\n';
  }

  void foreach_start(const ast::Statement& s) {
    Scope sc = scope();
    const Evaluator evaluator(info_, c_.state, sc);
    const SetValue source = evaluator.set(*s.source);
    const Pattern pattern(s.pattern, sc);
    auto run = std::make_shared<ForeachRun>();
    pattern.for_each_match(source.get(), [&](const Tuple&, const Bindings& bindings) {
      run->iterations.push_back(bindings);
      for (const auto& [name, value] : bindings) run->hash = hash_combine(run->hash, value);
      run->hash = hash_combine(run->hash, bindings.size());
      return true;
    });
    if (run->iterations.empty()) return;
    Kont k;
    k.kind = Kont::Kind::kForeach;
    k.next = &s;
    k.run = std::move(run);
    c_.kont.push_back(std::move(k));
    foreach_next();  // the first iteration starts now: one configuration fewer per loop
  }

  void foreach_next() {
    Kont& top = c_.kont.back();
    const ast::Statement& s = *top.next;
    const std::shared_ptr<const ForeachRun> run = top.run;
    const size_t index = top.count;
    if (index + 1 == run->iterations.size()) {
      c_.kont.pop_back();
    } else {
      ++top.count;
    }
    enter_binder(run->iterations[index], s.body);
  }

  void enter_binder(const Bindings& bindings, const ast::Block& body) {
    scope().bind(bindings);
    if (!bindings.empty()) {
      Kont pop;
      pop.kind = Kont::Kind::kPopBinders;
      pop.count = bindings.size();
      c_.kont.push_back(std::move(pop));
    }
    push_block(body);
  }

  void pick(const ast::Statement& s) {
    Scope sc = scope();
    auto candidates = pick_candidates(info_, s, c_.state, sc);
    std::vector<Tuple> tuples;
    tuples.reserve(candidates.size());
    for (const auto& candidate : candidates) tuples.push_back(candidate.first);
    const size_t chosen = chooser_.tuple(s, tuples);
    enter_binder(candidates.at(chosen).second, s.body);
  }

  void call(const ast::Statement& s) {
    std::vector<Value> arguments;
    {
      Scope sc = scope();
      const Evaluator evaluator(info_, c_.state, sc);
      for (const ast::ValueExpr& argument : s.arguments)
        arguments.push_back(evaluator.value(argument));
    }
    const ast::ActionDecl* action = info_.model().action(s.name.text);
    const ast::ProcDecl* procedure = action ? nullptr : info_.model().procedure(s.name.text);
    if (action == nullptr && procedure == nullptr) {
      fail("\"" + s.name.text + "\" is not a declared action or procedure", s.name.range);
    }
    const size_t expected = action ? action->parameters.size() : procedure->parameters.size();
    if (arguments.size() != expected) {
      fail("\"" + s.name.text + "\" takes " + std::to_string(expected) + " argument" +
               (expected == 1 ? "" : "s") + " but is called with " +
               std::to_string(arguments.size()),
           s.range);
    }
    if (action != nullptr) {
      perform_action(*action, arguments, s.range);
    } else {
      enter_procedure(*procedure, arguments, s.range);
    }
  }

  void enter_procedure(const ast::ProcDecl& procedure, const std::vector<Value>& arguments,
                       const SourceRange& site) {
    if (c_.activations.size() >= kMaxCallDepth) {
      fail("procedure calls nested deeper than " + std::to_string(kMaxCallDepth) +
               " (runaway recursion?)",
           site);
    }
    Activation activation;
    activation.owner = &procedure;
    for (size_t i = 0; i < procedure.parameters.size(); ++i) {
      activation.locals.insert_or_assign(procedure.parameters[i].name, arguments.at(i));
    }
    activation.description = "proc " + describe_call(procedure.name.text, arguments);
    activation.call_site = site;
    Kont ret;
    ret.kind = Kont::Kind::kReturn;
    c_.kont.push_back(std::move(ret));
    c_.activations.push_back(std::move(activation));
    push_block(procedure.body);
  }

  // Spec 8.4: bind the parameters in a new frame; the precondition; the signal (a setting
  // action binds its externals from the answer); the effect, atomically.
  void perform_action(const ast::ActionDecl& action, const std::vector<Value>& arguments,
                      const SourceRange& site) {
    // Built only when needed: planning executes actions by the million and mostly succeeds.
    const auto call_text = [&] { return describe_call(action.name.text, arguments); };
    transition_.action = true;
    try {
      if (world_ == nullptr && action.is_setting()) {
        throw ExecError("setting action " + action.name.text +
                            " in search: its answer cannot be known while planning",
                        site, /*abort_search=*/true);
      }
      chooser_.action(action, arguments, site);
      begin_step(site);
      Activation frame;
      frame.owner = &action;
      for (size_t i = 0; i < action.parameters.size(); ++i) {
        frame.locals.insert_or_assign(action.parameters[i].name, arguments.at(i));
      }
      Scope sc(frame, c_.globals);
      if (action.precondition) {
        Evaluator evaluator(info_, c_.state, sc);
        if (!evaluator.formula(*action.precondition)) {
          if (chooser_.replaying()) {
            fail(std::string(kDeviated) + "precondition of " + call_text() + " no longer holds",
                 action.precondition->range);
          }
          fail("precondition of " + call_text() + " is false", action.precondition->range);
        }
      }
      if (world_ != nullptr) act_in_world(action, arguments, frame, sc, site);
      if (action.effect) {
        const size_t mark = log_ != nullptr ? log_->mark() : 0;
        EffectContext context{info_,    c_.state, sc,
                              chooser_, log_,     world_ != nullptr ? world_->output() : nullptr};
        try {
          run_effect(*action.effect, context);
        } catch (const ExecError&) {
          if (log_ != nullptr) log_->undo_to(c_.state, mark);  // all of the effect, or none
          throw;
        }
      }
    } catch (ExecError& error) {
      error.stack().push_back(StackFrame{"action " + call_text(), site});
      throw;
    }
  }

  void act_in_world(const ast::ActionDecl& action, const std::vector<Value>& arguments,
                    Activation& frame, Scope& sc, const SourceRange& site) {
    TraceEntry entry;
    entry.step = step_number_;
    entry.action = action.name.text;
    entry.arguments = arguments;
    if (action.signal) {
      const Evaluator evaluator(info_, c_.state, sc);
      SignalRequest request;
      request.step = step_number_;
      request.action = action.name.text;
      request.arguments = arguments;
      request.signal = evaluator.value(*action.signal);
      for (const ast::Variable& v : action.externals) request.externals.push_back("$" + v.name);
      entry.signal = request.signal;
      const SignalResult result = world_->execute(request);
      const std::string call_text = describe_call(action.name.text, arguments);
      if (!result.ok) {
        fail("the system interface failed to execute " + call_text +
                 (result.error.empty() ? "" : ": " + result.error),
             site);
      }
      for (const ast::Variable& v : action.externals) {
        const auto it = result.bindings.find("$" + v.name);
        if (it == result.bindings.end()) {
          fail("the system interface's answer to " + call_text + " has no value for $" + v.name,
               site);
        }
        frame.locals.insert_or_assign(v.name, it->second);
        entry.bindings.emplace("$" + v.name, it->second);
      }
    } else if (action.is_setting()) {
      fail("setting action " + action.name.text + " has no signal to ask its externals with", site);
    }
    // Traced once the robot has acted: a failing effect afterwards does not undo the signal.
    world_->trace(entry);
  }

  const ProgramInfo& info_;
  Config& c_;
  Chooser& chooser_;
  World* world_;
  ChangeLog* log_;
  Transition transition_;
  uint64_t step_number_ = 0;
};

}  // namespace

Transition advance(const ProgramInfo& info, Config& config, Chooser& chooser, World* world,
                   ChangeLog* log) {
  return Machine(info, config, chooser, world, log).run();
}

}  // namespace yagi::runtime::engine
