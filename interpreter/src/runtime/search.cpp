#include "search.hpp"

#include <algorithm>
#include <cstdio>
#include <deque>
#include <memory>
#include <unordered_set>

#include "exec_error.hpp"

namespace yagi::runtime::engine {

namespace {

// A plan is shared along the search tree as a linked list of the decisions of each
// transition, so a node costs one pointer for it however long its plan is.
struct PlanLink {
  PlanLink() = default;
  PlanLink(const PlanLink&) = delete;
  PlanLink& operator=(const PlanLink&) = delete;
  // Unlinks the chain iteratively: a plan can be hundreds of thousands of transitions long,
  // and releasing the parents recursively would overflow the stack.
  ~PlanLink() {
    std::shared_ptr<const PlanLink> up = std::move(parent);
    while (up && up.use_count() == 1) up = std::move(up->parent);
  }

  mutable std::shared_ptr<const PlanLink> parent;  // mutable only for the destructor
  std::vector<PlanStep> steps;
  bool action = false;
};

struct Node {
  Config config;
  size_t hash = 0;
  std::shared_ptr<const PlanLink> plan;
};

struct NodeHash {
  size_t operator()(const Node* node) const { return node->hash; }
};
struct NodeEqual {
  bool operator()(const Node* a, const Node* b) const {
    return a->hash == b->hash && a->config == b->config;
  }
};
using NodeSet = std::unordered_set<const Node*, NodeHash, NodeEqual>;

std::string seconds_text(double seconds) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", seconds);
  return buffer;
}

class Planner {
 public:
  Planner(const ProgramInfo& info, const SearchLimits& limits, const SourceRange& at)
      : info_(info), limits_(limits), at_(at), last_progress_(std::chrono::steady_clock::now()) {}

  // Layer k holds the configurations first reached after k primitive actions, in the fixed
  // order. Within a layer, transitions that are not actions (tests, assignments, conditions,
  // choices) cost nothing and are followed depth-first in order, so the configurations of the
  // next layer, and the final configurations of this one, come out in the fixed order too:
  // the first final configuration met is the first of the shortest plans. A configuration is
  // marked visited when it is expanded (not when it is generated), so a configuration is
  // expanded at the first place the fixed order reaches it.
  Plan run(Config start) {
    const size_t start_hash = start.hash();
    std::vector<Node*> layer{make_node(std::move(start), nullptr, start_hash)};
    for (depth_ = 0;; ++depth_) {
      std::vector<Node*> next;
      queued_.clear();
      for (Node* root : layer) {
        std::vector<Node*> stack{root};
        while (!stack.empty()) {
          Node* node = stack.back();
          stack.pop_back();
          if (!expanded_.insert(node).second) continue;
          count_expansion();
          if (node->config.kont.empty()) return make_plan(*node);
          std::vector<Node*> free_successors;
          expand(*node, [&](Node* successor, bool action) {
            if (action) {
              queued_.insert(successor);
              next.push_back(successor);
            } else {
              free_successors.push_back(successor);
            }
          });
          stack.insert(stack.end(), free_successors.rbegin(), free_successors.rend());
        }
      }
      if (next.empty()) {
        fail("search found no plan (" + std::to_string(expanded_count_) + " states explored)", at_);
      }
      layer = std::move(next);
    }
  }

 private:
  Node* make_node(Config config, std::shared_ptr<const PlanLink> plan, size_t hash) {
    Node& node = arena_.emplace_back();
    node.hash = hash;
    node.config = std::move(config);
    node.plan = std::move(plan);
    return &node;
  }

  /// Every successor of `node` in the fixed order, through the odometer of an
  /// EnumeratingChooser: one run of the transition per combination of its decisions. A
  /// failing run (false test or precondition, empty pick, domain error) is a pruned branch.
  template <typename Emit>
  void expand(const Node& node, Emit&& emit) {
    std::vector<size_t> prefix;
    while (true) {
      EnumeratingChooser chooser(prefix);
      Node probe;
      probe.config = node.config;
      bool ok = true;
      Transition transition;
      try {
        transition = advance(info_, probe.config, chooser, nullptr, nullptr);
      } catch (ExecError& error) {
        if (error.abort_search()) throw;
        ok = false;
      }
      if (ok) {
        probe.hash = probe.config.hash();
        // Known already: expanded, or (after an action) waiting in the next layer.
        const bool known =
            expanded_.count(&probe) != 0 || (transition.action && queued_.count(&probe) != 0);
        if (!known) {
          std::shared_ptr<const PlanLink> plan = node.plan;
          if (!chooser.recorded().empty()) {
            auto link = std::make_shared<PlanLink>();
            link->parent = node.plan;
            link->steps = std::move(chooser.recorded());
            link->action = transition.action;
            plan = std::move(link);
          }
          Node* successor = make_node(std::move(probe.config), std::move(plan), probe.hash);
          emit(successor, transition.action);
        }
      }
      if (!chooser.next(prefix)) return;
    }
  }

  void count_expansion() {
    const auto now = std::chrono::steady_clock::now();
    if (limits_.cancel != nullptr && limits_.cancel->load()) {
      throw ExecError("cancelled (while searching)", at_, true);
    }
    const double elapsed = std::chrono::duration<double>(now - limits_.run_start).count();
    if (limits_.timeout_seconds > 0 && elapsed > limits_.timeout_seconds) {
      throw ExecError("search gave up: timed out after " + seconds_text(limits_.timeout_seconds) +
                          " s (--timeout), after expanding " + std::to_string(expanded_count_) +
                          " states",
                      at_, true);
    }
    if (limits_.max_states != 0 && expanded_count_ >= limits_.max_states) {
      throw ExecError("search gave up after expanding " + std::to_string(expanded_count_) +
                          " states (--search-max-states)",
                      at_, true);
    }
    ++expanded_count_;
    if (limits_.progress && now - last_progress_ >= std::chrono::milliseconds(500)) {
      last_progress_ = now;
      const double seconds = std::chrono::duration<double>(now - planning_start_).count();
      limits_.progress(SearchProgress{expanded_count_, depth_, seconds});
    }
  }

  Plan make_plan(const Node& final_node) const {
    Plan plan;
    plan.expanded = expanded_count_;
    std::vector<const PlanLink*> links;
    for (const PlanLink* link = final_node.plan.get(); link != nullptr; link = link->parent.get()) {
      links.push_back(link);
    }
    for (auto it = links.rbegin(); it != links.rend(); ++it) {
      plan.steps.insert(plan.steps.end(), (*it)->steps.begin(), (*it)->steps.end());
      if ((*it)->action) ++plan.actions;
    }
    return plan;
  }

  const ProgramInfo& info_;
  const SearchLimits& limits_;
  SourceRange at_;
  std::deque<Node> arena_;  // a deque: nodes never move, so the sets may hold pointers
  NodeSet expanded_;
  NodeSet queued_;  // the configurations already in the next layer
  uint64_t expanded_count_ = 0;
  uint64_t depth_ = 0;
  std::chrono::steady_clock::time_point planning_start_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point last_progress_;
};

}  // namespace

Plan find_plan(const ProgramInfo& info, Config start, const SearchLimits& limits,
               const SourceRange& at) {
  return Planner(info, limits, at).run(std::move(start));
}

}  // namespace yagi::runtime::engine
