#include "choosers.hpp"

#include <algorithm>

#include "exec_error.hpp"
#include "frames.hpp"

namespace yagi::runtime::engine {

// ------------------------------------------------------------------ enumerating

size_t EnumeratingChooser::decide(size_t count) {
  const size_t point = taken_.size();
  const size_t index = point < prefix_.size() ? prefix_[point] : 0;
  taken_.push_back(index);
  counts_.push_back(count);
  return index;
}

size_t EnumeratingChooser::branch(const ast::Statement& at, size_t count) {
  const size_t index = decide(count);
  PlanStep step;
  step.kind = PlanStep::Kind::kBranch;
  step.at = &at;
  step.branch = index;
  recorded_.push_back(std::move(step));
  return index;
}

size_t EnumeratingChooser::tuple(const ast::Statement& at, const std::vector<Tuple>& candidates) {
  const size_t index = decide(candidates.size());
  PlanStep step;
  step.kind = PlanStep::Kind::kTuple;
  step.at = &at;
  step.tuple = candidates[index];
  recorded_.push_back(std::move(step));
  return index;
}

void EnumeratingChooser::action(const ast::ActionDecl& decl, const std::vector<Value>& arguments,
                                const SourceRange&) {
  PlanStep step;
  step.kind = PlanStep::Kind::kAction;
  step.at = &decl;
  step.arguments = arguments;
  recorded_.push_back(std::move(step));
}

bool EnumeratingChooser::next(std::vector<size_t>& prefix) const {
  for (size_t point = taken_.size(); point > 0; --point) {
    if (taken_[point - 1] + 1 < counts_[point - 1]) {
      prefix.assign(taken_.begin(), taken_.begin() + static_cast<std::ptrdiff_t>(point));
      ++prefix.back();
      return true;
    }
  }
  return false;
}

// ------------------------------------------------------------------ replay

const PlanStep& ReplayChooser::expect(PlanStep::Kind kind, const void* at,
                                      const SourceRange& range) {
  if (position_ >= plan_.size()) {
    fail(std::string(kDeviated) + "the plan is complete, but the program goes on", range);
  }
  const PlanStep& step = plan_[position_];
  if (step.kind != kind || step.at != at) {
    fail(std::string(kDeviated) + "the program took a different path than the plan", range);
  }
  ++position_;
  return step;
}

size_t ReplayChooser::branch(const ast::Statement& at, size_t count) {
  const PlanStep& step = expect(PlanStep::Kind::kBranch, &at, at.range);
  if (step.branch >= count) fail(std::string(kDeviated) + "no such branch", at.range);
  return step.branch;
}

size_t ReplayChooser::tuple(const ast::Statement& at, const std::vector<Tuple>& candidates) {
  const PlanStep& step = expect(PlanStep::Kind::kTuple, &at, at.range);
  const auto it = std::find(candidates.begin(), candidates.end(), step.tuple);
  if (it == candidates.end()) {
    fail(std::string(kDeviated) + "the planned pick " + format_tuple(step.tuple) +
             " no longer matches",
         at.range);
  }
  return static_cast<size_t>(it - candidates.begin());
}

void ReplayChooser::action(const ast::ActionDecl& decl, const std::vector<Value>& arguments,
                           const SourceRange& at) {
  if (position_ < plan_.size() && plan_[position_].kind == PlanStep::Kind::kAction &&
      plan_[position_].at == &decl && plan_[position_].arguments != arguments) {
    const auto* planned = static_cast<const ast::ActionDecl*>(plan_[position_].at);
    fail(std::string(kDeviated) + "the plan executes " +
             describe_call(planned->name.text, plan_[position_].arguments) + " here, not " +
             describe_call(decl.name.text, arguments),
         at);
  }
  expect(PlanStep::Kind::kAction, &decl, at);
}

}  // namespace yagi::runtime::engine
