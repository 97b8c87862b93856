// Pass 2: every relation, callable and variable occurrence resolved to its symbol, and the
// checks that need scopes and context (spec 2-8).
//
// Variables (spec 8.3). A frame is opened by each action, procedure and event body; it holds
// the parameters, a setting action's external variables (visible in the effect only: they
// are bound by the robot's answer to the signal) and the locals assigned in the body.
// Binders (exists, all, pick, foreach, and the pattern of a membership test) bind their
// pattern's unbound variables for their body only. Top-level assignments create globals.
//
// "Unbound variable" (E031) is reported only where it is certain: in a body, a variable that
// is neither a parameter, a binder, a global nor assigned anywhere in that body; at top
// level, a variable read before the first top-level assignment to it. A read that only
// *might* precede the assignment (a loop, a branch) is left to the runtime.

#include <optional>
#include <set>

#include "analyzer.hpp"
#include "yagi/ast/domain.hpp"
#include "yagi/syntax/keywords.hpp"

namespace yagi::sema {

namespace {

/// Collects the names a body assigns (`$x = ...;`) anywhere, nested statements included.
void collect_assigned(const ast::Block& block, std::set<std::string>& out);

void collect_assigned(const ast::Statement& s, std::set<std::string>& out) {
  if (s.kind == ast::Statement::Kind::kVariableAssign) out.insert(s.variable.name);
  collect_assigned(s.body, out);
  if (s.else_body) collect_assigned(*s.else_body, out);
  for (const ast::Block& b : s.branches) collect_assigned(b, out);
}

void collect_assigned(const ast::Block& block, std::set<std::string>& out) {
  for (const ast::Statement& s : block.statements) collect_assigned(s, out);
}

class Resolver {
 public:
  explicit Resolver(Analysis& analysis) : a_(analysis) {}

  void run() {
    collect_globals();
    for (item_ = 0; item_ < a_.program.items.size(); ++item_) {
      std::visit([&](const auto& node) { walk_item(node); }, a_.program.items[item_]->node);
    }
  }

 private:
  struct Frame {
    std::unordered_map<std::string, SymbolId> variables;
    std::set<std::string> assigned_anywhere;
    ast::NodeId owner = ast::kNoNode;
  };
  using BinderScope = std::unordered_map<std::string, SymbolId>;

  // ---------------------------------------------------------------- globals

  void collect_globals() {
    for (ItemIndex i = 0; i < a_.program.items.size(); ++i) {
      if (const auto* s = std::get_if<ast::Statement>(&a_.program.items[i]->node)) {
        collect_globals(*s, i);
      }
    }
  }

  void collect_globals(const ast::Statement& s, ItemIndex item) {
    if (s.kind == ast::Statement::Kind::kVariableAssign && !s.variable.name.empty() &&
        a_.globals.count(s.variable.name) == 0) {
      const SymbolId symbol = a_.model.add_symbol(
          Symbol{SymbolKind::kGlobal, s.variable.name, s.variable.id, s.variable.range});
      a_.globals.emplace(s.variable.name, Analysis::Global{symbol, item});
      first_global_assignment_[s.variable.name] = s.variable.range;
    }
    for (const auto& st : s.body.statements) collect_globals(st, item);
    if (s.else_body) {
      for (const auto& st : s.else_body->statements) collect_globals(st, item);
    }
    for (const auto& b : s.branches) {
      for (const auto& st : b.statements) collect_globals(st, item);
    }
  }

  // ---------------------------------------------------------------- items

  void walk_item(const ast::RelationDecl&) {}
  void walk_item(const ast::SenseDecl&) {}
  void walk_item(const ast::IncludeDirective&) {}

  void walk_item(const ast::Statement& s) {
    frame_ = nullptr;
    walk(s);
  }

  void walk_item(const ast::ActionDecl& decl) {
    Frame frame;
    frame.owner = decl.id;
    frame_ = &frame;
    bind_parameters(decl.parameters, SymbolKind::kParameter, decl.id);
    std::vector<std::pair<std::string, SymbolId>> externals;
    for (const ast::Variable& v : decl.externals) {
      externals.emplace_back(v.name, declare_variable(v, SymbolKind::kExternal, decl.id));
    }
    for (const auto& external : externals) hidden_externals_.insert(external.first);
    if (decl.precondition) walk(*decl.precondition);
    if (decl.signal) walk_reads(*decl.signal);
    hidden_externals_.clear();
    if (decl.effect) {
      for (const auto& [name, symbol] : externals) frame.variables[name] = symbol;
      collect_assigned(*decl.effect, frame.assigned_anywhere);
      in_effect_ = true;
      walk(*decl.effect);
      in_effect_ = false;
    }
    frame_ = nullptr;
  }

  void walk_item(const ast::ProcDecl& decl) {
    Frame frame;
    frame.owner = decl.id;
    frame_ = &frame;
    bind_parameters(decl.parameters, SymbolKind::kParameter, decl.id);
    collect_assigned(decl.body, frame.assigned_anywhere);
    walk(decl.body);
    frame_ = nullptr;
  }

  void walk_item(const ast::EventDecl& decl) {
    Frame frame;
    frame.owner = decl.id;
    frame_ = &frame;
    bind_parameters(decl.parameters, SymbolKind::kParameter, decl.id);
    collect_assigned(decl.body, frame.assigned_anywhere);
    in_effect_ = true;  // an event body is an effect block (spec 4)
    walk(decl.body);
    in_effect_ = false;
    frame_ = nullptr;
  }

  void bind_parameters(const std::vector<ast::Variable>& parameters, SymbolKind kind,
                       ast::NodeId owner) {
    for (const ast::Variable& v : parameters) {
      frame_->variables[v.name] = declare_variable(v, kind, owner);
    }
  }

  SymbolId declare_variable(const ast::Variable& v, SymbolKind kind, ast::NodeId owner) {
    const SymbolId symbol = a_.model.add_symbol(Symbol{kind, v.name, v.id, v.range, owner});
    a_.model.add_occurrence(v.id, v.range, symbol);
    return symbol;
  }

  // ---------------------------------------------------------------- statements

  void walk(const ast::Block& block) {
    for (const ast::Statement& s : block.statements) walk(s);
  }

  void not_in_effect(const ast::Statement& s, const char* what) {
    if (!in_effect_) return;
    a_.report(Code::kNotAllowedInEffect, s.keyword.valid() ? s.keyword : s.range,
              std::string(what) +
                  " is not allowed in an effect block; effects may only assign, and use if, "
                  "foreach and pick (spec 4)");
  }

  void walk(const ast::Statement& s) {
    using K = ast::Statement::Kind;
    switch (s.kind) {
      case K::kCall:
        not_in_effect(s, "an action or procedure call");
        for (const ast::ValueExpr& arg : s.arguments) walk_reads(arg);
        resolve_call(s);
        break;
      case K::kFluentAssign:
        walk_assignment(s);
        break;
      case K::kVariableAssign:
        if (s.value) walk_reads(*s.value);
        assign_variable(s.variable);
        break;
      case K::kQuery:
        resolve_relation(s.name);
        break;
      case K::kTest:
        not_in_effect(s, "`test`");
        if (s.condition) walk(*s.condition);
        break;
      case K::kIf:
        if (s.condition) walk(*s.condition);
        walk(s.body);
        if (s.else_body) walk(*s.else_body);
        break;
      case K::kWhile:
        not_in_effect(s, "`while`");
        if (s.condition) walk(*s.condition);
        walk(s.body);
        break;
      case K::kForeach:
      case K::kPick:
        walk_binder_statement(s);
        break;
      case K::kChoose:
        not_in_effect(s, "`choose`");
        for (const ast::Block& b : s.branches) walk(b);
        break;
      case K::kSearch:
        not_in_effect(s, "`search`");
        walk(s.body);
        break;
      case K::kEmpty:
        break;
    }
  }

  void walk_binder_statement(const ast::Statement& s) {
    const ast::RelationDecl* source = nullptr;
    if (s.source) source = walk_set(*s.source);
    binders_.emplace_back();
    bind_pattern(s.pattern);
    check_pattern(s.pattern, s.source.get(), source);
    walk(s.body);
    binders_.pop_back();
  }

  void resolve_call(const ast::Statement& s) {
    if (s.name.text.empty() || syntax::is_keyword(s.name.text)) return;
    const ast::ActionDecl* action = a_.model.action(s.name.text);
    const ast::ProcDecl* procedure = a_.model.procedure(s.name.text);
    if (action == nullptr && procedure == nullptr) {
      std::string message = quoted(s.name.text) + " is not a declared action or procedure";
      if (a_.model.relation(s.name.text) != nullptr) {
        message += " (it is a relation)";
      } else if (a_.model.event(s.name.text) != nullptr) {
        message += " (it is an exogenous event; the robot triggers events, programs cannot)";
      }
      a_.report(Code::kUndeclaredCallable, s.name.range, message);
      return;
    }
    const ast::NodeId decl = action ? action->id : procedure->id;
    const SourceRange& decl_range = action ? action->name.range : procedure->name.range;
    note_occurrence(s.name, decl, decl_range);
    const size_t expected = action ? action->parameters.size() : procedure->parameters.size();
    if (s.arguments.size() != expected) {
      Diagnostic& d = a_.report(Code::kWrongArgumentCount, s.name.range,
                                quoted(s.name.text) + " takes " + std::to_string(expected) +
                                    " argument" + (expected == 1 ? "" : "s") +
                                    " but is called with " + std::to_string(s.arguments.size()));
      d.related.push_back({decl_range, "declared here"});
    }
  }

  void walk_assignment(const ast::Statement& s) {
    const ast::RelationDecl* target = resolve_relation(s.name);
    if (target != nullptr && target->is_fact && frame_ != nullptr) {
      a_.report(Code::kFactAssignedInBody, s.name.range,
                "fact " + quoted(target->name.text) +
                    " may be assigned only by top-level statements, not inside an action, "
                    "procedure or event; declare it as a `fluent` if it changes");
    }
    if (!s.set_value) return;
    walk_set(*s.set_value);
    if (target == nullptr) return;
    check_assigned_tuples(*s.set_value, *target, s.assign_op != ast::AssignOp::kRemove);
  }

  /// Arity of every tuple that flows into `target`, and (for tuples that are added) the
  /// domains of their constant elements and of `_` expansions.
  void check_assigned_tuples(const ast::SetExpr& set, const ast::RelationDecl& target, bool added) {
    using K = ast::SetExpr::Kind;
    switch (set.kind) {
      case K::kRelation: {
        const ast::RelationDecl* other = a_.model.relation(set.relation.text);
        if (other != nullptr && other->columns.size() != target.columns.size()) {
          a_.report(Code::kTupleArity, set.range,
                    quoted(other->name.text) + " has arity " +
                        std::to_string(other->columns.size()) + " but " + quoted(target.name.text) +
                        " has arity " + std::to_string(target.columns.size()));
        }
        break;
      }
      case K::kLiteral:
        for (const ast::Tuple& tuple : set.tuples) check_assigned_tuple(tuple, target, added);
        break;
      case K::kUnion:
        if (set.left) check_assigned_tuples(*set.left, target, added);
        if (set.right) check_assigned_tuples(*set.right, target, added);
        break;
      case K::kDifference:
        if (set.left) check_assigned_tuples(*set.left, target, added);
        if (set.right) check_assigned_tuples(*set.right, target, false);
        break;
    }
  }

  void check_assigned_tuple(const ast::Tuple& tuple, const ast::RelationDecl& target, bool added) {
    if (tuple.elements.size() != target.columns.size()) {
      report_arity(tuple, target);
      return;
    }
    for (size_t column = 0; column < tuple.elements.size(); ++column) {
      const ast::Atom& atom = tuple.elements[column];
      const ast::Domain& domain = target.columns[column];
      if (atom.kind == ast::Atom::Kind::kWildcard && domain.is_string) {
        a_.report(Code::kWildcardOverString, atom.range,
                  "`_` would stand for every value of column " + std::to_string(column + 1) +
                      " of " + quoted(target.name.text) +
                      ", but that column's domain is `String` (unbounded)");
      } else if (added && atom.kind == ast::Atom::Kind::kString &&
                 !ast::domain_contains(domain, atom.text)) {
        Diagnostic& d = a_.report(Code::kDomainViolation, atom.range,
                                  "\"" + atom.text + "\" is not in the domain of column " +
                                      std::to_string(column + 1) + " of " +
                                      quoted(target.name.text) + " " + ast::domain_text(domain) +
                                      "; the assignment would fail with a domain error");
        d.related.push_back({domain.range, "domain declared here"});
      }
    }
  }

  void report_arity(const ast::Tuple& tuple, const ast::RelationDecl& relation) {
    Diagnostic& d = a_.report(Code::kTupleArity, tuple.range,
                              "tuple has " + std::to_string(tuple.elements.size()) + " element" +
                                  (tuple.elements.size() == 1 ? "" : "s") + " but " +
                                  quoted(relation.name.text) + " has arity " +
                                  std::to_string(relation.columns.size()));
    d.related.push_back({relation.name.range, "declared here"});
  }

  // ---------------------------------------------------------------- formulas

  void walk(const ast::Formula& f) {
    using K = ast::Formula::Kind;
    switch (f.kind) {
      case K::kTrue:
      case K::kFalse:
        break;
      case K::kMembership: {
        const ast::RelationDecl* source = f.source ? walk_set(*f.source) : nullptr;
        binders_.emplace_back();
        bind_pattern(f.pattern);
        check_pattern(f.pattern, f.source.get(), source);
        binders_.pop_back();
        break;
      }
      case K::kExists:
      case K::kAll: {
        const ast::RelationDecl* source = f.source ? walk_set(*f.source) : nullptr;
        binders_.emplace_back();
        bind_pattern(f.pattern);
        check_pattern(f.pattern, f.source.get(), source);
        if (f.left) walk(*f.left);
        binders_.pop_back();
        break;
      }
      case K::kCompare:
        walk_comparison(f);
        break;
      case K::kNot:
      case K::kAnd:
      case K::kOr:
      case K::kImplies:
        if (f.left) walk(*f.left);
        if (f.right) walk(*f.right);
        break;
    }
  }

  void walk_comparison(const ast::Formula& f) {
    if (f.lhs.value) walk_reads(*f.lhs.value);
    if (f.lhs.set) walk_set(*f.lhs.set);
    if (f.rhs.value) walk_reads(*f.rhs.value);
    if (f.rhs.set) walk_set(*f.rhs.set);
    const bool lhs_ok = f.lhs.value || f.lhs.set;
    const bool rhs_ok = f.rhs.value || f.rhs.set;
    if (!lhs_ok || !rhs_ok) return;
    if (f.lhs.is_set() != f.rhs.is_set()) {
      const bool left_is_set = f.lhs.is_set();
      a_.report(Code::kValueSetComparison, f.range,
                std::string("cannot compare ") + (left_is_set ? "a set" : "a value") + " with " +
                    (left_is_set ? "a value" : "a set") +
                    "; write the value as a tuple to test membership (`<$x> in S`) or "
                    "compare two sets");
      return;
    }
    if (f.lhs.is_set()) {
      const auto left = set_arity(a_, *f.lhs.set);
      const auto right = set_arity(a_, *f.rhs.set);
      if (left && right && *left != *right) {
        a_.report(Code::kTupleArity, f.range,
                  "compared sets have different arities (" + std::to_string(*left) + " and " +
                      std::to_string(*right) + ")");
      }
    }
  }

  /// Arity and domains of a pattern against its source, when the source is a relation.
  void check_pattern(const ast::Tuple& pattern, const ast::SetExpr* source_expr,
                     const ast::RelationDecl* relation) {
    if (source_expr == nullptr) return;
    const auto arity = set_arity(a_, *source_expr);
    if (arity && *arity != pattern.elements.size()) {
      if (relation != nullptr) {
        report_arity(pattern, *relation);
      } else {
        const size_t n = pattern.elements.size();
        a_.report(Code::kTupleArity, pattern.range,
                  "pattern has " + std::to_string(n) + (n == 1 ? " element" : " elements") +
                      " but the set has arity " + std::to_string(*arity));
      }
      return;
    }
    if (relation == nullptr || pattern.elements.size() != relation->columns.size()) return;
    for (size_t column = 0; column < pattern.elements.size(); ++column) {
      const ast::Atom& atom = pattern.elements[column];
      const ast::Domain& domain = relation->columns[column];
      if (atom.kind == ast::Atom::Kind::kString && !ast::domain_contains(domain, atom.text)) {
        a_.report(Code::kPatternOutsideDomain, atom.range,
                  "\"" + atom.text + "\" is not in the domain of column " +
                      std::to_string(column + 1) + " of " + quoted(relation->name.text) + " " +
                      ast::domain_text(domain) + ", so this pattern never matches");
      }
    }
  }

  // ---------------------------------------------------------------- sets and values

  /// Walks a set expression (its variables are reads); returns the relation it names, if it
  /// is a plain relation reference.
  const ast::RelationDecl* walk_set(const ast::SetExpr& set) {
    using K = ast::SetExpr::Kind;
    switch (set.kind) {
      case K::kRelation:
        return resolve_relation(set.relation);
      case K::kLiteral:
        for (const ast::Tuple& tuple : set.tuples) {
          for (const ast::Atom& atom : tuple.elements) walk_read(atom);
        }
        return nullptr;
      case K::kUnion:
      case K::kDifference:
        if (set.left) walk_set(*set.left);
        if (set.right) walk_set(*set.right);
        return nullptr;
    }
    return nullptr;
  }

  void walk_reads(const ast::ValueExpr& value) {
    for (const ast::Atom& atom : value.parts) walk_read(atom);
  }

  void walk_read(const ast::Atom& atom) {
    if (atom.kind == ast::Atom::Kind::kUnknown) {
      report_unknown(atom);
    } else if (atom.kind == ast::Atom::Kind::kVariable) {
      read_variable(atom.text, atom.id, atom.range);
    }
  }

  void report_unknown(const ast::Atom& atom) {
    a_.report(Code::kUnknownUnsupported, atom.range,
              "`*` (unknown value, incomplete knowledge) is reserved and not supported");
  }

  // ---------------------------------------------------------------- names

  const ast::RelationDecl* resolve_relation(const ast::Name& name) {
    // A keyword here is the debris of a syntax error, which is reported already.
    if (name.text.empty() || syntax::is_keyword(name.text)) return nullptr;
    const ast::RelationDecl* decl = a_.model.relation(name.text);
    if (decl == nullptr) {
      std::string message = quoted(name.text) + " is not a declared fluent or fact";
      if (a_.model.action(name.text) || a_.model.procedure(name.text)) {
        message += " (it is an action or procedure)";
      }
      a_.report(Code::kUndeclaredRelation, name.range, message);
      return nullptr;
    }
    note_occurrence(name, decl->id, decl->name.range);
    return decl;
  }

  /// Records a name occurrence, and at top level checks it is declared before this item.
  void note_occurrence(const ast::Name& name, ast::NodeId decl, const SourceRange& decl_range) {
    const auto symbol = a_.declaration_symbol.find(decl);
    if (symbol != a_.declaration_symbol.end()) {
      a_.model.add_occurrence(name.id, name.range, symbol->second);
    }
    if (frame_ != nullptr) return;
    const auto declared = a_.declared_at.find(decl);
    if (declared != a_.declared_at.end() && declared->second > item_) {
      Diagnostic& d = a_.report(Code::kUsedBeforeDeclaration, name.range,
                                quoted(name.text) + " is used here but declared only at " +
                                    a_.where(decl_range) +
                                    "; top-level items run in order, so declare it first");
      d.related.push_back({decl_range, "declared here"});
    }
  }

  // ---------------------------------------------------------------- variables

  std::optional<SymbolId> lookup(const std::string& name, const SourceRange& at) const {
    for (auto scope = binders_.rbegin(); scope != binders_.rend(); ++scope) {
      const auto it = scope->find(name);
      if (it != scope->end()) return it->second;
    }
    if (frame_ != nullptr) {
      const auto it = frame_->variables.find(name);
      if (it != frame_->variables.end()) return it->second;
    }
    const auto global = a_.globals.find(name);
    if (global == a_.globals.end()) return std::nullopt;
    if (frame_ != nullptr) return global->second.symbol;  // bodies run after top level started
    // At top level a global exists once its first assignment has run.
    const SourceRange& first = first_global_assignment_.at(name);
    const bool earlier_item = global->second.item < item_;
    const bool earlier_in_item =
        global->second.item == item_ && first.file == at.file && first.bytes.begin < at.bytes.begin;
    if (earlier_item || earlier_in_item) return global->second.symbol;
    return std::nullopt;
  }

  void read_variable(const std::string& name, ast::NodeId occurrence, const SourceRange& range) {
    if (auto symbol = lookup(name, range)) {
      a_.model.add_occurrence(occurrence, range, *symbol);
      return;
    }
    if (frame_ != nullptr && frame_->assigned_anywhere.count(name) != 0) {
      // Assigned elsewhere in this body: maybe bound at run time (a loop); resolve to the
      // local so references and rename still work.
      const SymbolId symbol =
          a_.model.add_symbol(Symbol{SymbolKind::kLocal, name, occurrence, range, frame_->owner});
      frame_->variables[name] = symbol;
      a_.model.add_occurrence(occurrence, range, symbol);
      return;
    }
    std::string message = quoted("$" + name) + " is read but never bound";
    if (frame_ == nullptr && a_.globals.count(name) != 0) {
      message = quoted("$" + name) + " is read before its first assignment at " +
                a_.where(first_global_assignment_.at(name));
    } else if (frame_ != nullptr) {
      message +=
          ": it is not a parameter, not bound by a pattern, not assigned in this body "
          "and not a global";
    }
    a_.report(Code::kUnboundVariable, range, message);
  }

  void assign_variable(const ast::Variable& v) {
    if (v.name.empty()) return;
    if (frame_ == nullptr) {
      a_.model.add_occurrence(v.id, v.range, a_.globals.at(v.name).symbol);
      return;
    }
    for (auto scope = binders_.rbegin(); scope != binders_.rend(); ++scope) {
      const auto it = scope->find(v.name);
      if (it != scope->end()) {
        a_.model.add_occurrence(v.id, v.range, it->second);
        return;
      }
    }
    const auto it = frame_->variables.find(v.name);
    if (it != frame_->variables.end()) {
      a_.model.add_occurrence(v.id, v.range, it->second);
      return;
    }
    // `$x = v;` binds $x in the current frame (spec 8.2), shadowing a global.
    frame_->variables[v.name] = declare_variable(v, SymbolKind::kLocal, frame_->owner);
  }

  /// A pattern's bound variables are matched (reads); its unbound ones are bound here, in the
  /// innermost binder scope. A variable occurring twice binds once and then matches.
  void bind_pattern(const ast::Tuple& pattern) {
    for (const ast::Atom& atom : pattern.elements) {
      if (atom.kind == ast::Atom::Kind::kUnknown) {
        report_unknown(atom);
        continue;
      }
      if (atom.kind != ast::Atom::Kind::kVariable) continue;
      if (auto symbol = lookup(atom.text, atom.range)) {
        a_.model.add_occurrence(atom.id, atom.range, *symbol);
        continue;
      }
      const ast::NodeId owner = frame_ ? frame_->owner : ast::kNoNode;
      const SymbolId symbol =
          a_.model.add_symbol(Symbol{SymbolKind::kBinder, atom.text, atom.id, atom.range, owner});
      binders_.back()[atom.text] = symbol;
      a_.model.add_occurrence(atom.id, atom.range, symbol);
    }
  }

  Analysis& a_;
  ItemIndex item_ = 0;
  Frame* frame_ = nullptr;
  std::vector<BinderScope> binders_;
  bool in_effect_ = false;
  std::unordered_map<std::string, SourceRange> first_global_assignment_;
  std::set<std::string> hidden_externals_;  // externals not yet bound (precondition, signal)
};

}  // namespace

std::optional<size_t> set_arity(const Analysis& analysis, const ast::SetExpr& set) {
  using K = ast::SetExpr::Kind;
  switch (set.kind) {
    case K::kRelation: {
      const ast::RelationDecl* decl = analysis.model.relation(set.relation.text);
      if (decl == nullptr) return std::nullopt;
      return decl->columns.size();
    }
    case K::kLiteral:
      if (set.tuples.empty()) return std::nullopt;
      return set.tuples.front().elements.size();
    case K::kUnion:
    case K::kDifference: {
      std::optional<size_t> left = set.left ? set_arity(analysis, *set.left) : std::nullopt;
      if (left) return left;
      return set.right ? set_arity(analysis, *set.right) : std::nullopt;
    }
  }
  return std::nullopt;
}

void resolve_program(Analysis& analysis) { Resolver(analysis).run(); }

}  // namespace yagi::sema
