#include "evaluator.hpp"

#include <algorithm>

#include "exec_error.hpp"

namespace yagi::runtime::engine {

namespace {

[[noreturn]] void fail_unknown(const ast::Atom& atom) {
  fail("`*` (unknown value, incomplete knowledge) is not supported", atom.range);
}

[[noreturn]] void fail_unbound(const ast::Atom& atom) {
  fail("$" + atom.text + " is unbound", atom.range);
}

bool compare_values_by(ast::CompareOp op, const Value& a, const Value& b) {
  switch (op) {
    case ast::CompareOp::kEq:
      return a == b;
    case ast::CompareOp::kNe:
      return a != b;
    case ast::CompareOp::kLt:
      return compare_values(a, b) < 0;
    case ast::CompareOp::kLe:
      return compare_values(a, b) <= 0;
    case ast::CompareOp::kGt:
      return compare_values(a, b) > 0;
    case ast::CompareOp::kGe:
      return compare_values(a, b) >= 0;
  }
  return false;
}

bool subset(const TupleSet& a, const TupleSet& b) {
  return a.size() <= b.size() && std::includes(b.begin(), b.end(), a.begin(), a.end(), TupleLess());
}

bool compare_sets_by(ast::CompareOp op, const TupleSet& a, const TupleSet& b) {
  switch (op) {
    case ast::CompareOp::kEq:
      return a == b;
    case ast::CompareOp::kNe:
      return a != b;
    case ast::CompareOp::kLe:
      return subset(a, b);
    case ast::CompareOp::kLt:
      return a.size() < b.size() && subset(a, b);
    case ast::CompareOp::kGe:
      return subset(b, a);
    case ast::CompareOp::kGt:
      return b.size() < a.size() && subset(b, a);
  }
  return false;
}

}  // namespace

std::string arity_message(const Tuple& tuple, const RelationInfo& relation) {
  return "domain error: " + format_tuple(tuple) + " has " + std::to_string(tuple.size()) +
         " element" + (tuple.size() == 1 ? "" : "s") + " but \"" + relation.name() +
         "\" has arity " + std::to_string(relation.arity());
}

// ------------------------------------------------------------------ patterns

Pattern::Pattern(const ast::Tuple& tuple, const Scope& scope) {
  bool leading = true;
  for (const ast::Atom& atom : tuple.elements) {
    Element element;
    switch (atom.kind) {
      case ast::Atom::Kind::kString:
        element.kind = Kind::kConstant;
        element.value = atom.text;
        break;
      case ast::Atom::Kind::kWildcard:
        element.kind = Kind::kAny;
        break;
      case ast::Atom::Kind::kUnknown:
        fail_unknown(atom);
      case ast::Atom::Kind::kVariable: {
        if (const Value* bound = scope.lookup(atom.text)) {
          element.kind = Kind::kConstant;
          element.value = *bound;
          break;
        }
        const auto earlier = std::find(slots_.begin(), slots_.end(), atom.text);
        if (earlier != slots_.end()) {
          element.kind = Kind::kSame;
          element.slot = slot_elements_[static_cast<size_t>(earlier - slots_.begin())];
        } else {
          element.kind = Kind::kBind;
          element.slot = slots_.size();
          slots_.push_back(atom.text);
          slot_elements_.push_back(elements_.size());
        }
        break;
      }
    }
    leading = leading && element.kind == Kind::kConstant;
    if (leading) prefix_.push_back(element.value);
    elements_.push_back(std::move(element));
  }
}

bool Pattern::has_prefix(const Tuple& tuple) const {
  if (tuple.size() < prefix_.size()) return false;
  return std::equal(prefix_.begin(), prefix_.end(), tuple.begin());
}

bool Pattern::matches(const Tuple& tuple) const {
  if (tuple.size() != elements_.size()) return false;
  for (size_t i = 0; i < elements_.size(); ++i) {
    const Element& element = elements_[i];
    if (element.kind == Kind::kConstant) {
      if (tuple[i] != element.value) return false;
    } else if (element.kind == Kind::kSame) {
      if (tuple[i] != tuple[element.slot]) return false;
    }
  }
  return true;
}

void Pattern::bind(const Tuple& tuple, Bindings& out) const {
  out.resize(slots_.size());
  for (size_t slot = 0; slot < slots_.size(); ++slot) {
    out[slot].first = slots_[slot];
    out[slot].second = tuple[slot_elements_[slot]];
  }
}

std::vector<std::pair<Tuple, Bindings>> Pattern::all_matches(const TupleSet& set) const {
  std::vector<std::pair<Tuple, Bindings>> matches;
  for_each_match(set, [&](const Tuple& tuple, const Bindings& bindings) {
    matches.emplace_back(tuple, bindings);
    return true;
  });
  return matches;
}

// ------------------------------------------------------------------ values and sets

Value Evaluator::atom(const ast::Atom& atom) const {
  switch (atom.kind) {
    case ast::Atom::Kind::kString:
      return atom.text;
    case ast::Atom::Kind::kVariable:
      if (const Value* bound = scope_.lookup(atom.text)) return *bound;
      fail_unbound(atom);
    case ast::Atom::Kind::kWildcard:
      fail("`_` is not a value", atom.range);
    case ast::Atom::Kind::kUnknown:
      fail_unknown(atom);
  }
  fail("unexpected atom", atom.range);
}

Value Evaluator::value(const ast::ValueExpr& expr) const {
  if (expr.parts.size() == 1) return atom(expr.parts.front());
  Value out;
  for (const ast::Atom& part : expr.parts) out += atom(part);
  return out;
}

void Evaluator::add_literal_tuple(const ast::Tuple& tuple, const RelationInfo* target,
                                  TupleSet& out) const {
  Tuple values(tuple.elements.size());
  std::vector<size_t> wildcards;
  for (size_t i = 0; i < tuple.elements.size(); ++i) {
    const ast::Atom& element = tuple.elements[i];
    if (element.kind == ast::Atom::Kind::kWildcard) {
      wildcards.push_back(i);
    } else {
      values[i] = atom(element);
    }
  }
  if (wildcards.empty()) {
    out.insert(std::move(values));
    return;
  }
  const ast::Atom& first = tuple.elements[wildcards.front()];
  if (target == nullptr) {
    fail(
        "`_` in a set literal stands for a whole column domain only on the right side of a "
        "fluent assignment",
        first.range);
  }
  if (tuple.elements.size() != target->arity()) fail(arity_message(values, *target), tuple.range);
  for (const size_t column : wildcards) {
    if (target->columns[column].any) {
      fail("`_` over column " + std::to_string(column + 1) + " of \"" + target->name() +
               "\", whose domain is `String` (unbounded)",
           tuple.elements[column].range);
    }
    if (target->columns[column].values.empty()) return;  // an empty product
  }
  // The cartesian product of the wildcard columns' domains, as an odometer.
  std::vector<size_t> position(wildcards.size(), 0);
  while (true) {
    for (size_t w = 0; w < wildcards.size(); ++w) {
      values[wildcards[w]] = target->columns[wildcards[w]].values[position[w]];
    }
    out.insert(values);
    size_t w = wildcards.size();
    while (w > 0) {
      --w;
      if (++position[w] < target->columns[wildcards[w]].values.size()) break;
      position[w] = 0;
      if (w == 0) return;
    }
  }
}

SetValue Evaluator::set(const ast::SetExpr& expr, const RelationInfo* target) const {
  using K = ast::SetExpr::Kind;
  switch (expr.kind) {
    case K::kRelation:
      return SetValue::view(state_.relation(info_.relation(expr.relation).index));
    case K::kLiteral: {
      TupleSet tuples;
      for (const ast::Tuple& tuple : expr.tuples) add_literal_tuple(tuple, target, tuples);
      return SetValue::own(std::move(tuples));
    }
    case K::kUnion: {
      TupleSet left = set(*expr.left, target).take();
      const SetValue right = set(*expr.right, target);
      left.insert(right.get().begin(), right.get().end());
      return SetValue::own(std::move(left));
    }
    case K::kDifference: {
      TupleSet left = set(*expr.left, target).take();
      const SetValue right = set(*expr.right, target);
      for (const Tuple& tuple : right.get()) left.erase(tuple);
      return SetValue::own(std::move(left));
    }
  }
  fail("unexpected set expression", expr.range);
}

// ------------------------------------------------------------------ formulas

bool Evaluator::compare(const ast::Formula& f) {
  if (f.lhs.is_set() != f.rhs.is_set()) {
    fail("cannot compare a value with a set", f.range);
  }
  if (!f.lhs.is_set()) return compare_values_by(f.op, value(*f.lhs.value), value(*f.rhs.value));
  const SetValue left = set(*f.lhs.set);
  const SetValue right = set(*f.rhs.set);
  return compare_sets_by(f.op, left.get(), right.get());
}

bool Evaluator::quantifier(const ast::Formula& f) {
  const SetValue source = set(*f.source);
  const Pattern pattern(f.pattern, scope_);
  const bool exists = f.kind == ast::Formula::Kind::kExists;
  // exists: true at the first match whose `such` holds; all: false at the first that fails.
  bool result = !exists;
  pattern.for_each_match(source.get(), [&](const Tuple&, const Bindings& bindings) {
    bool holds = true;
    if (f.left) {
      BinderGuard guard(scope_, bindings);
      holds = formula(*f.left);
    }
    if (holds == exists) {
      result = exists;
      return false;
    }
    return true;
  });
  return result;
}

bool Evaluator::formula(const ast::Formula& f) {
  using K = ast::Formula::Kind;
  switch (f.kind) {
    case K::kTrue:
      return true;
    case K::kFalse:
      return false;
    case K::kMembership: {
      const SetValue source = set(*f.source);
      const Pattern pattern(f.pattern, scope_);
      bool found = false;
      pattern.for_each_match(source.get(), [&](const Tuple&, const Bindings&) {
        found = true;
        return false;
      });
      return found;
    }
    case K::kCompare:
      return compare(f);
    case K::kNot:
      return !formula(*f.left);
    case K::kAnd:
      return formula(*f.left) && formula(*f.right);
    case K::kOr:
      return formula(*f.left) || formula(*f.right);
    case K::kImplies:
      return !formula(*f.left) || formula(*f.right);
    case K::kExists:
    case K::kAll:
      return quantifier(f);
  }
  fail("unexpected formula", f.range);
}

}  // namespace yagi::runtime::engine
