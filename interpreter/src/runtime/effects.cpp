#include "effects.hpp"

#include "evaluator.hpp"
#include "exec_error.hpp"
#include "format.hpp"

namespace yagi::runtime::engine {

namespace {

void check_added(const TupleSet& added, const RelationInfo& target, const SourceRange& range) {
  for (const Tuple& tuple : added) {
    if (tuple.size() != target.arity()) fail(arity_message(tuple, target), range);
    for (size_t column = 0; column < tuple.size(); ++column) {
      if (!target.columns[column].admits(tuple[column])) {
        fail("domain error: " + quote(tuple[column]) + " is not in the domain of column " +
                 std::to_string(column + 1) + " of \"" + target.name() + "\" (in " +
                 format_tuple(tuple) + ")",
             range);
      }
    }
  }
}

void run_statement(const ast::Statement& s, EffectContext& context);

void run_block(const ast::Block& block, EffectContext& context) {
  for (const ast::Statement& s : block.statements) run_statement(s, context);
}

void run_statement(const ast::Statement& s, EffectContext& context) {
  using K = ast::Statement::Kind;
  switch (s.kind) {
    case K::kFluentAssign:
      assign_relation(context.info, s, context.state, context.scope, context.log);
      return;
    case K::kVariableAssign: {
      const Evaluator evaluator(context.info, context.state, context.scope);
      context.scope.assign(s.variable.name, evaluator.value(*s.value));
      return;
    }
    case K::kIf: {
      Evaluator evaluator(context.info, context.state, context.scope);
      if (evaluator.formula(*s.condition)) {
        run_block(s.body, context);
      } else if (s.else_body) {
        run_block(*s.else_body, context);
      }
      return;
    }
    case K::kForeach: {
      const Evaluator evaluator(context.info, context.state, context.scope);
      // S is evaluated once, before the first iteration changes anything.
      const TupleSet source = evaluator.set(*s.source).take();
      const Pattern pattern(s.pattern, context.scope);
      for (const auto& [tuple, bindings] : pattern.all_matches(source)) {
        BinderGuard guard(context.scope, bindings);
        run_block(s.body, context);
      }
      return;
    }
    case K::kPick: {
      const auto candidates = pick_candidates(context.info, s, context.state, context.scope);
      std::vector<Tuple> tuples;
      tuples.reserve(candidates.size());
      for (const auto& candidate : candidates) tuples.push_back(candidate.first);
      const size_t chosen = context.chooser.tuple(s, tuples);
      BinderGuard guard(context.scope, candidates.at(chosen).second);
      run_block(s.body, context);
      return;
    }
    case K::kQuery:
      if (context.output != nullptr) {
        const RelationInfo& relation = context.info.relation(s.name);
        *context.output << format_relation(relation.name(), context.state.relation(relation.index))
                        << '\n';
      }
      return;
    case K::kEmpty:
      return;
    case K::kCall:
    case K::kTest:
    case K::kWhile:
    case K::kChoose:
    case K::kSearch:
      break;
  }
  fail("this statement is not allowed in an effect block (spec 4)", s.range);
}

}  // namespace

void assign_relation(const ProgramInfo& info, const ast::Statement& s, State& state, Scope& scope,
                     ChangeLog* log) {
  const RelationInfo& target = info.relation(s.name);
  const Evaluator evaluator(info, state, scope);
  // The right side completely first (`F = F + G;` is a union); `_` expands over F's domains.
  TupleSet value = evaluator.set(*s.set_value, &target).take();
  if (s.assign_op != ast::AssignOp::kRemove) check_added(value, target, s.range);
  const RelationIndex index = target.index;
  const auto insert = [&](const Tuple& tuple) {
    if (state.insert(index, tuple) && log != nullptr) log->record(index, tuple, true);
  };
  const auto erase = [&](const Tuple& tuple) {
    if (state.erase(index, tuple) && log != nullptr) log->record(index, tuple, false);
  };
  switch (s.assign_op) {
    case ast::AssignOp::kAssign: {
      const TupleSet& old = state.relation(index);
      if (log == nullptr) {
        // Planning: replacing the relation is one move, and an unchanged relation stays
        // shared with the configuration it came from.
        if (value != old) state.set(index, std::move(value));
        return;
      }
      // Online: apply the difference tuple by tuple, so the log can undo it.
      std::vector<Tuple> removed;
      for (const Tuple& tuple : old) {
        if (value.count(tuple) == 0) removed.push_back(tuple);
      }
      for (const Tuple& tuple : removed) erase(tuple);
      for (const Tuple& tuple : value) insert(tuple);
      return;
    }
    case ast::AssignOp::kAdd:
      for (const Tuple& tuple : value) insert(tuple);
      return;
    case ast::AssignOp::kRemove:
      for (const Tuple& tuple : value) erase(tuple);
      return;
  }
}

void ChangeLog::undo_to(State& state, size_t mark) {
  while (changes_.size() > mark) {
    const Change& change = changes_.back();
    if (change.inserted) {
      state.erase(change.relation, change.tuple);
    } else {
      state.insert(change.relation, change.tuple);
    }
    changes_.pop_back();
  }
}

void run_effect(const ast::Block& block, EffectContext& context) { run_block(block, context); }

std::string source_text(const ProgramInfo& info, const SourceRange& range) {
  if (!range.valid() || range.file >= info.program().sources.size()) return "";
  return std::string(info.program().sources.file(range.file).slice(range.bytes));
}

std::vector<std::pair<Tuple, Bindings>> pick_candidates(const ProgramInfo& info,
                                                        const ast::Statement& pick,
                                                        const State& state, Scope& scope) {
  const Evaluator evaluator(info, state, scope);
  const SetValue source = evaluator.set(*pick.source);
  const Pattern pattern(pick.pattern, scope);
  auto candidates = pattern.all_matches(source.get());
  if (candidates.empty()) {
    fail("pick: no tuple of " + source_text(info, pick.source->range) + " matches " +
             source_text(info, pick.pattern.range),
         pick.keyword.valid() ? pick.keyword : pick.range);
  }
  return candidates;
}

}  // namespace yagi::runtime::engine
