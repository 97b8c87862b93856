// Setting actions are not allowed inside `search` (spec 8.5), neither directly nor through
// any chain of procedure calls: their results cannot be known while planning. Each offending
// call inside a search block gets one diagnostic naming the whole chain.

#include <optional>
#include <unordered_map>

#include "analyzer.hpp"

namespace yagi::sema {

namespace {

struct Step {
  std::string callee;
  SourceRange call;  // the call's name
};
using Chain = std::vector<Step>;

class SearchChecker {
 public:
  explicit SearchChecker(Analysis& analysis) : a_(analysis) {}

  void run() {
    for (const ast::Item* item : a_.program.items) {
      if (const auto* s = std::get_if<ast::Statement>(&item->node)) find_searches(*s);
      if (const auto* p = std::get_if<ast::ProcDecl>(&item->node)) find_searches(p->body);
    }
  }

 private:
  void find_searches(const ast::Block& block) {
    for (const ast::Statement& s : block.statements) find_searches(s);
  }

  void find_searches(const ast::Statement& s) {
    if (s.kind == ast::Statement::Kind::kSearch) {
      check_search(s);
      return;  // a nested search is covered by the enclosing one's calls
    }
    for_each_child_block(s, [&](const ast::Block& b) { find_searches(b); });
  }

  template <typename F>
  static void for_each_child_block(const ast::Statement& s, F&& f) {
    f(s.body);
    if (s.else_body) f(*s.else_body);
    for (const ast::Block& b : s.branches) f(b);
  }

  void check_search(const ast::Statement& search) {
    std::vector<const ast::Statement*> calls;
    collect_calls(search.body, calls);
    for (const ast::Statement* call : calls) {
      std::optional<Chain> chain = chain_from_call(*call);
      if (!chain) continue;
      const SourceRange& at = search.keyword.valid() ? search.keyword : search.range;
      std::string message = "setting action in search: search at " + a_.where(at);
      for (size_t i = 0; i < chain->size(); ++i) {
        const Step& step = (*chain)[i];
        message += " → calls " + step.callee + "()";
        if (i + 1 == chain->size()) message += " (setting action)";
        message += " at " + a_.where(step.call);
      }
      message += "; a setting action's answer cannot be known while planning";
      Diagnostic& d = a_.report(Code::kSettingActionInSearch, call->name.range, message);
      d.related.push_back({at, "the search block"});
      for (size_t i = 1; i < chain->size(); ++i) {
        d.related.push_back({(*chain)[i].call, "calls " + (*chain)[i].callee + "()"});
      }
    }
  }

  void collect_calls(const ast::Block& block, std::vector<const ast::Statement*>& out) {
    for (const ast::Statement& s : block.statements) {
      if (s.kind == ast::Statement::Kind::kCall) out.push_back(&s);
      for_each_child_block(s, [&](const ast::Block& b) { collect_calls(b, out); });
    }
  }

  /// The chain from a call to a setting action, if the callee is one or reaches one.
  std::optional<Chain> chain_from_call(const ast::Statement& call) {
    const ast::ActionDecl* action = a_.model.action(call.name.text);
    if (action != nullptr) {
      if (!action->is_setting()) return std::nullopt;
      return Chain{{call.name.text, call.name.range}};
    }
    const ast::ProcDecl* procedure = a_.model.procedure(call.name.text);
    if (procedure == nullptr) return std::nullopt;
    std::optional<Chain> rest = chain_from_procedure(*procedure);
    if (!rest) return std::nullopt;
    Chain chain{{call.name.text, call.name.range}};
    chain.insert(chain.end(), rest->begin(), rest->end());
    return chain;
  }

  /// Memoised; a procedure on the current path (recursion) contributes nothing new.
  std::optional<Chain> chain_from_procedure(const ast::ProcDecl& procedure) {
    if (const auto it = memo_.find(procedure.id); it != memo_.end()) return it->second;
    memo_[procedure.id] = std::nullopt;  // cycle guard
    std::vector<const ast::Statement*> calls;
    collect_calls(procedure.body, calls);
    std::optional<Chain> found;
    for (const ast::Statement* call : calls) {
      found = chain_from_call(*call);
      if (found) break;
    }
    memo_[procedure.id] = found;
    return found;
  }

  Analysis& a_;
  std::unordered_map<ast::NodeId, std::optional<Chain>> memo_;
};

}  // namespace

void check_search_blocks(Analysis& analysis) { SearchChecker(analysis).run(); }

}  // namespace yagi::sema
