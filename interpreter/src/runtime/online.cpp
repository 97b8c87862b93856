#include "online.hpp"

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <stdexcept>

#include "effects.hpp"
#include "search.hpp"

namespace yagi::runtime::engine {

namespace {

std::string seconds_text(double seconds) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", seconds);
  return buffer;
}

SourceRange range_of(const Kont& k) {
  if ((k.kind == Kont::Kind::kStatements || k.kind == Kont::Kind::kForeach) && k.next != nullptr) {
    return k.next->range;
  }
  if (k.kind == Kont::Kind::kInvoke) return k.invocation->site;
  return {};
}

}  // namespace

OnlineDriver::OnlineDriver(const frontend::Program& program, const sema::SemanticModel& model,
                           SystemInterface& system, RunOptions options)
    : program_(&program),
      system_(system),
      options_(std::move(options)),
      random_(options_.seed),
      chooser_(options_.choice == ChoiceMode::kFirst ? static_cast<Chooser&>(first_)
                                                     : static_cast<Chooser&>(random_)) {
  info_.emplace(program, model);
  live_.state = State(info_->relations().size());
  live_.activations.emplace_back();  // the top level
}

void OnlineDriver::start() {
  start_time_ = std::chrono::steady_clock::now();
  steps_at_start_ = steps_;
  const size_t relations = info_->relations().size();
  if (options_.store == nullptr || declared_relations_ == relations) return;
  // The first declaration empties the store; a later one (the program gained relations)
  // recreates every table, so the relations that already have contents are written again.
  const bool rewrite = declared_relations_.has_value();
  options_.store->declare(info_->schema());
  declared_relations_ = relations;
  if (!rewrite) return;
  std::vector<RelationIndex> filled;
  for (RelationIndex i = 0; i < live_.state.size(); ++i) {
    if (!live_.state.relation(i).empty()) filled.push_back(i);
  }
  options_.store->commit(live_.state, filled);
}

Outcome OnlineDriver::run() { return run_items(0, program_->items.size()); }

Outcome OnlineDriver::run_prefix(size_t end) {
  return run_items(0, std::min(end, program_->items.size()));
}

Outcome OnlineDriver::run_items(size_t first, size_t end) {
  try {
    start();
  } catch (const std::exception& error) {
    return failed(ExecError(error.what(), {}), {});
  }
  const std::vector<const ast::Item*>& items = program_->items;
  for (size_t i = first; i < end; ++i) {
    const auto* statement = std::get_if<ast::Statement>(&items[i]->node);
    if (statement == nullptr) continue;  // declarations take effect by being in the model
    Outcome outcome = execute(Kont::statement(*statement));
    if (!outcome.ok) return outcome;
  }
  return Outcome{};
}

namespace {

bool same_columns(const RelationInfo& a, const RelationInfo& b) {
  if (a.arity() != b.arity()) return false;
  for (size_t i = 0; i < a.arity(); ++i) {
    if (a.columns[i].any != b.columns[i].any || a.columns[i].values != b.columns[i].values) {
      return false;
    }
  }
  return true;
}

/// Why `next` cannot take over the state laid out for `current`, or "" when it can: every
/// relation of `current` must be declared at the same position, the same way, in `next`.
std::string incompatibility(const ProgramInfo& current, const ProgramInfo& next) {
  const auto& before = current.relations();
  const auto& after = next.relations();
  for (size_t i = 0; i < before.size(); ++i) {
    if (i >= after.size()) return "the new program does not declare " + before[i].name();
    if (after[i].name() != before[i].name() || after[i].decl->is_fact != before[i].decl->is_fact ||
        !same_columns(after[i], before[i])) {
      return "the new program declares " + after[i].name() + " where the current one declares " +
             before[i].name() + ", or declares it differently";
    }
  }
  return "";
}

}  // namespace

Outcome OnlineDriver::run_extension(const frontend::Program& program,
                                    const sema::SemanticModel& model, size_t first_item) {
  ProgramInfo next(program, model);
  const std::string problem = incompatibility(*info_, next);
  if (!problem.empty()) {
    throw std::invalid_argument(
        "cannot continue with a program that does not extend the current one: " + problem);
  }
  program_ = &program;
  info_.emplace(std::move(next));
  while (live_.state.size() < info_->relations().size()) live_.state.add_relation();
  return run_items(first_item, program_->items.size());
}

Outcome OnlineDriver::call(const std::string& name, const std::vector<Value>& arguments) {
  try {
    start();
  } catch (const std::exception& error) {
    return failed(ExecError(error.what(), {}), {});
  }
  auto invocation = std::make_shared<Invocation>();
  invocation->action = info_->model().action(name);
  invocation->procedure = invocation->action ? nullptr : info_->model().procedure(name);
  invocation->arguments = arguments;
  if (invocation->action == nullptr && invocation->procedure == nullptr) {
    return failed(ExecError("\"" + name + "\" is not a declared action or procedure", {}), {});
  }
  const auto& parameters =
      invocation->action ? invocation->action->parameters : invocation->procedure->parameters;
  invocation->site =
      invocation->action ? invocation->action->name.range : invocation->procedure->name.range;
  if (parameters.size() != arguments.size()) {
    return failed(ExecError("\"" + name + "\" takes " + std::to_string(parameters.size()) +
                                " argument" + (parameters.size() == 1 ? "" : "s") +
                                " but is called with " + std::to_string(arguments.size()),
                            invocation->site),
                  {});
  }
  Kont k;
  k.kind = Kont::Kind::kInvoke;
  k.invocation = std::move(invocation);
  return execute(std::move(k));
}

Outcome OnlineDriver::execute(Kont first) {
  live_.kont.push_back(std::move(first));
  SourceRange at;
  try {
    while (!live_.kont.empty()) {
      const SourceRange here = range_of(live_.kont.back());
      if (here.valid()) at = here;
      check_stop(at);  // also between steps: a runaway recursion takes no steps
      const Transition transition = advance(*info_, live_, chooser_, this, &log_);
      if (transition.step) {
        process_events(steps_);
        commit();  // the store reflects the last completed step
      }
    }
    commit();
  } catch (const ExecError& error) {
    return failed(error, at);
  } catch (const std::exception& error) {  // a backend or the store gave up
    return failed(ExecError(error.what(), at), at);
  }
  return Outcome{};
}

Outcome OnlineDriver::failed(const ExecError& error, const SourceRange& fallback) {
  Failure failure;
  failure.message = error.message();
  failure.range = error.range().valid() ? error.range() : fallback;
  failure.stack = error.stack();
  for (size_t i = live_.activations.size(); i > 1; --i) {
    const Activation& activation = live_.activations[i - 1];
    failure.stack.push_back(StackFrame{activation.description, activation.call_site});
  }
  // The run stops at this top-level item; what completed stays (spec 8.4). Leave the machine
  // ready for the next item or call().
  live_.kont.clear();
  live_.activations.resize(1);
  live_.activations.front().binders.clear();
  chooser_.set_replay(nullptr);
  replay_.reset();
  try {
    commit();
  } catch (const std::exception& store_error) {
    failure.message += " (and the store failed: " + std::string(store_error.what()) + ")";
  }
  return Outcome{false, std::move(failure)};
}

void OnlineDriver::check_stop(const SourceRange& at) const {
  if (options_.cancel != nullptr && options_.cancel->load()) throw ExecError("cancelled", at);
  if (options_.timeout_seconds > 0) {
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time_).count();
    if (elapsed > options_.timeout_seconds) {
      throw ExecError(
          "timed out after " + seconds_text(options_.timeout_seconds) + " s (--timeout)", at);
    }
  }
}

uint64_t OnlineDriver::begin_step(const SourceRange& at) {
  check_stop(at);
  const uint64_t taken = steps_ - steps_at_start_;
  if (options_.max_steps != 0 && taken >= options_.max_steps) {
    throw ExecError("stopped after " + std::to_string(taken) + " steps (--max-steps)", at);
  }
  return ++steps_;
}

SignalResult OnlineDriver::execute(const SignalRequest& request) {
  return system_.execute(request);
}

void OnlineDriver::trace(const TraceEntry& entry) {
  if (options_.trace) options_.trace(entry);
}

void OnlineDriver::begin_search(Config& config, const ast::Statement& search) {
  Config start;
  start.state = config.state;
  start.globals = config.globals;
  // Only the search's own frame is reachable from its body (lexical scope), so the callers'
  // frames stay out of the planning configurations and out of their identity.
  start.activations.push_back(config.activations.back());
  if (!search.body.statements.empty()) start.kont.push_back(Kont::statements(search.body));
  SearchLimits limits;
  limits.max_states = options_.search_max_states;
  limits.run_start = start_time_;
  limits.timeout_seconds = options_.timeout_seconds;
  limits.cancel = options_.cancel;
  limits.progress = options_.progress;
  const SourceRange at = search.keyword.valid() ? search.keyword : search.range;
  Plan plan = find_plan(*info_, std::move(start), limits, at);
  search_states_ += plan.expanded;
  // Execute the plan online: the same body again, with the plan's decisions.
  replay_ = std::make_unique<ReplayChooser>(std::move(plan.steps));
  chooser_.set_replay(replay_.get());
  Kont end;
  end.kind = Kont::Kind::kEndPlan;
  end.next = &search;
  config.kont.push_back(std::move(end));
  if (!search.body.statements.empty()) config.kont.push_back(Kont::statements(search.body));
}

// The search block is done. Decisions of the plan may be left over when an event made the
// program finish sooner than planned (a loop whose goal now holds): the block still
// completed successfully, which is all the plan was for, so that is not a deviation. The
// other way round — the program needing a decision or action beyond the plan — is one
// (ReplayChooser reports it).
void OnlineDriver::end_search(const SourceRange&) {
  chooser_.set_replay(nullptr);
  replay_.reset();
}

void OnlineDriver::process_events(uint64_t step) {
  for (const ExogenousEvent& event : system_.poll_events(step)) process_event(event);
}

// An event that cannot run is reported and dropped (spec 8.6). That includes an event whose
// body fails — a domain error, or an empty pick: like an action's effect, the body applies
// all or nothing, so the state stays exactly as it was, and the run goes on (the robot's
// report was bad, the program is not at fault).
void OnlineDriver::process_event(const ExogenousEvent& event) {
  const ast::EventDecl* decl = info_->model().event(event.name);
  if (decl == nullptr) {
    warn("exogenous event \"" + event.name + "\" is not declared; dropped");
    return;
  }
  const auto& parameters = decl->parameters;
  std::vector<Value> values(parameters.size());
  const bool positional = event.positional || (event.by_name.empty() && !event.by_position.empty());
  const size_t given = positional ? event.by_position.size() : event.by_name.size();
  if (given != parameters.size()) {
    warn("exogenous event \"" + event.name + "\" takes " + std::to_string(parameters.size()) +
         " value" + (parameters.size() == 1 ? "" : "s") + " but " + std::to_string(given) +
         (given == 1 ? " was" : " were") + " given; dropped");
    return;
  }
  if (positional) {
    values = event.by_position;
  } else {
    std::vector<bool> seen(parameters.size(), false);
    for (const auto& [given_name, value] : event.by_name) {
      const std::string name =
          !given_name.empty() && given_name[0] == '$' ? given_name.substr(1) : given_name;
      size_t i = 0;
      while (i < parameters.size() && parameters[i].name != name) ++i;
      if (i == parameters.size() || seen[i]) {
        warn("exogenous event \"" + event.name + "\" " +
             (i == parameters.size() ? "has no parameter $" : "was given twice the value of $") +
             name + "; dropped");
        return;
      }
      seen[i] = true;
      values[i] = value;
    }
  }
  Activation frame;
  frame.owner = decl;
  for (size_t i = 0; i < parameters.size(); ++i) {
    frame.locals.insert_or_assign(parameters[i].name, values[i]);
  }
  Scope scope(frame, live_.globals);
  // Events are not part of any plan: their picks use the run's own choice mode.
  EffectContext context{*info_, live_.state, scope, chooser_.base(), &log_, options_.output};
  const size_t mark = log_.mark();
  try {
    run_effect(decl->body, context);
  } catch (const ExecError& error) {
    log_.undo_to(live_.state, mark);
    warn("exogenous event " + describe_call(event.name, values) + " failed and was dropped, " +
         "the state is unchanged: " + error.message());
  }
}

void OnlineDriver::commit() {
  if (options_.store == nullptr) {
    log_.clear();
    return;
  }
  std::vector<bool> dirty(live_.state.size(), false);
  for (const ChangeLog::Change& change : log_.changes()) dirty[change.relation] = true;
  std::vector<RelationIndex> changed;
  for (RelationIndex i = 0; i < dirty.size(); ++i) {
    if (dirty[i]) changed.push_back(i);
  }
  if (!changed.empty()) options_.store->commit(live_.state, changed);
  log_.clear();
}

void OnlineDriver::warn(const std::string& message) const {
  if (options_.warning) {
    options_.warning(message);
  } else {
    std::cerr << "yagi: warning: " << message << '\n';
  }
}

}  // namespace yagi::runtime::engine
