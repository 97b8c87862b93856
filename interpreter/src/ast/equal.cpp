// Structural equality of ASTs (equal.hpp).
//
// One Comparer walks both trees in step and stops at the first difference, remembering where
// it is: the formatter reports that place when it refuses its own output. Recursion depth is
// bounded by lowering, which cuts nesting off at 1000 levels.

#include "yagi/ast/equal.hpp"

#include <algorithm>
#include <string_view>
#include <utility>
#include <variant>

namespace yagi::ast {

namespace {

class Comparer {
 public:
  const std::optional<Mismatch>& mismatch() const { return mismatch_; }

  bool file(const File& a, const File& b) {
    size_t i = 0;
    size_t j = 0;
    while (true) {
      i = skip_empty_items(a, i);
      j = skip_empty_items(b, j);
      if (i == a.items.size() || j == b.items.size()) {
        if (i == a.items.size() && j == b.items.size()) {
          return true;
        }
        return fail(i < a.items.size() ? item_range(a.items[i]) : SourceRange{},
                    j < b.items.size() ? item_range(b.items[j]) : SourceRange{},
                    "number of top-level items");
      }
      if (!item(a.items[i], b.items[j])) {
        return false;
      }
      ++i;
      ++j;
    }
  }

  bool formula(const Formula& a, const Formula& b) {
    if (a.kind != b.kind) return fail(a, b, "formula kind");
    if (a.parentheses != b.parentheses) return fail(a, b, "formula parentheses");
    if (a.op != b.op) return fail(a, b, "comparison operator");
    return tuple(a.pattern, b.pattern) && set_ptr(a.source, b.source, a, b) &&
           operand(a.lhs, b.lhs, a, b) && operand(a.rhs, b.rhs, a, b) &&
           formula_ptr(a.left, b.left, a, b) && formula_ptr(a.right, b.right, a, b);
  }

  bool set(const SetExpr& a, const SetExpr& b) {
    if (a.kind != b.kind) return fail(a, b, "set expression kind");
    if (a.from_tuple != b.from_tuple) return fail(a, b, "tuple written as a set");
    if (!name(a.relation, b.relation)) return false;
    if (a.tuples.size() != b.tuples.size()) return fail(a, b, "number of set elements");
    for (size_t i = 0; i < a.tuples.size(); ++i) {
      if (!tuple(a.tuples[i], b.tuples[i])) return false;
    }
    return set_ptr(a.left, b.left, a, b) && set_ptr(a.right, b.right, a, b);
  }

  bool statement(const Statement& a, const Statement& b) {
    if (a.kind != b.kind) return fail(a, b, "statement kind");
    if (a.assign_op != b.assign_op) return fail(a, b, "assignment operator");
    if (!name(a.name, b.name) || !variable(a.variable, b.variable)) return false;
    if (a.arguments.size() != b.arguments.size()) return fail(a, b, "number of arguments");
    for (size_t i = 0; i < a.arguments.size(); ++i) {
      if (!value(a.arguments[i], b.arguments[i])) return false;
    }
    if (!set_ptr(a.set_value, b.set_value, a, b) || !value_ptr(a.value, b.value, a, b) ||
        !formula_ptr(a.condition, b.condition, a, b) || !tuple(a.pattern, b.pattern) ||
        !set_ptr(a.source, b.source, a, b) || !block(a.body, b.body)) {
      return false;
    }
    if (a.else_body.has_value() != b.else_body.has_value()) return fail(a, b, "`else` branch");
    if (a.else_body && !block(*a.else_body, *b.else_body)) return false;
    if (a.branches.size() != b.branches.size()) return fail(a, b, "number of `choose` branches");
    for (size_t i = 0; i < a.branches.size(); ++i) {
      if (!block(a.branches[i], b.branches[i])) return false;
    }
    return true;
  }

  bool block(const Block& a, const Block& b) {
    size_t i = 0;
    size_t j = 0;
    while (true) {
      i = skip_empty(a.statements, i);
      j = skip_empty(b.statements, j);
      if (i == a.statements.size() || j == b.statements.size()) {
        if (i == a.statements.size() && j == b.statements.size()) {
          return true;
        }
        return fail(i < a.statements.size() ? a.statements[i].range : a.range,
                    j < b.statements.size() ? b.statements[j].range : b.range,
                    "number of statements in a block");
      }
      if (!statement(a.statements[i], b.statements[j])) {
        return false;
      }
      ++i;
      ++j;
    }
  }

 private:
  static size_t skip_empty(const std::vector<Statement>& statements, size_t at) {
    while (at < statements.size() && statements[at].kind == Statement::Kind::kEmpty) {
      ++at;
    }
    return at;
  }

  static size_t skip_empty_items(const File& file, size_t at) {
    while (at < file.items.size()) {
      const auto* statement = std::get_if<Statement>(&file.items[at].node);
      if (statement == nullptr || statement->kind != Statement::Kind::kEmpty) {
        break;
      }
      ++at;
    }
    return at;
  }

  static SourceRange item_range(const Item& item) {
    return std::visit([](const auto& node) { return node.range; }, item.node);
  }

  bool fail(SourceRange a, SourceRange b, std::string what) {
    if (!mismatch_) {
      mismatch_ = Mismatch{a, b, std::move(what)};
    }
    return false;
  }
  bool fail(const Node& a, const Node& b, std::string what) {
    return fail(a.range, b.range, std::move(what));
  }

  bool name(const Name& a, const Name& b) {
    return a.text == b.text || fail(a, b, "name `" + a.text + "` / `" + b.text + "`");
  }
  bool variable(const Variable& a, const Variable& b) {
    return a.name == b.name || fail(a, b, "variable `$" + a.name + "` / `$" + b.name + "`");
  }
  bool variables(const std::vector<Variable>& a, const std::vector<Variable>& b, const Node& pa,
                 const Node& pb) {
    if (a.size() != b.size()) return fail(pa, pb, "number of parameters");
    for (size_t i = 0; i < a.size(); ++i) {
      if (!variable(a[i], b[i])) return false;
    }
    return true;
  }

  bool atom(const Atom& a, const Atom& b) {
    if (a.kind != b.kind) return fail(a, b, "kind of tuple element or value");
    return a.text == b.text || fail(a, b, "text of a string or variable");
  }
  bool atoms(const std::vector<Atom>& a, const std::vector<Atom>& b, const Node& pa,
             const Node& pb) {
    if (a.size() != b.size()) return fail(pa, pb, "number of elements");
    for (size_t i = 0; i < a.size(); ++i) {
      if (!atom(a[i], b[i])) return false;
    }
    return true;
  }

  bool value(const ValueExpr& a, const ValueExpr& b) { return atoms(a.parts, b.parts, a, b); }
  bool tuple(const Tuple& a, const Tuple& b) {
    if (a.bare_value != b.bare_value) return fail(a, b, "bare value written for a 1-tuple");
    return atoms(a.elements, b.elements, a, b);
  }

  bool operand(const Operand& a, const Operand& b, const Node& pa, const Node& pb) {
    if (a.is_set() != b.is_set()) return fail(pa, pb, "comparison operand kind");
    return value_ptr(a.value, b.value, pa, pb) && set_ptr(a.set, b.set, pa, pb);
  }

  // The *_ptr helpers: both null is equal, one null is a difference (reported at the parents).
  template <class T, class Compare>
  bool both(const std::unique_ptr<T>& a, const std::unique_ptr<T>& b, const Node& pa,
            const Node& pb, const char* what, Compare compare) {
    if (!a || !b) {
      return (!a && !b) || fail(pa, pb, what);
    }
    return compare(*a, *b);
  }
  bool formula_ptr(const std::unique_ptr<Formula>& a, const std::unique_ptr<Formula>& b,
                   const Node& pa, const Node& pb) {
    return both(a, b, pa, pb, "presence of a formula",
                [&](const Formula& x, const Formula& y) { return formula(x, y); });
  }
  bool set_ptr(const std::unique_ptr<SetExpr>& a, const std::unique_ptr<SetExpr>& b, const Node& pa,
               const Node& pb) {
    return both(a, b, pa, pb, "presence of a set expression",
                [&](const SetExpr& x, const SetExpr& y) { return set(x, y); });
  }
  bool value_ptr(const std::unique_ptr<ValueExpr>& a, const std::unique_ptr<ValueExpr>& b,
                 const Node& pa, const Node& pb) {
    return both(a, b, pa, pb, "presence of a value",
                [&](const ValueExpr& x, const ValueExpr& y) { return value(x, y); });
  }

  bool domain(const Domain& a, const Domain& b) {
    if (a.is_string != b.is_string) return fail(a, b, "`String` domain");
    if (a.values.size() != b.values.size()) return fail(a, b, "number of domain values");
    for (size_t i = 0; i < a.values.size(); ++i) {
      const DomainValue& x = a.values[i];
      const DomainValue& y = b.values[i];
      if (x.text != y.text || x.from_range != y.from_range) {
        return fail(x.range, y.range, "domain value");
      }
    }
    return true;
  }

  bool doc(const std::string& a, const std::string& b, const Node& pa, const Node& pb) {
    return a == b || fail(pa, pb, "doc comment");
  }

  bool decl(const RelationDecl& a, const RelationDecl& b) {
    if (a.is_fact != b.is_fact) return fail(a, b, "fluent or fact");
    if (!name(a.name, b.name) || !doc(a.doc, b.doc, a, b)) return false;
    if (a.columns.size() != b.columns.size()) return fail(a, b, "arity");
    for (size_t i = 0; i < a.columns.size(); ++i) {
      if (!domain(a.columns[i], b.columns[i])) return false;
    }
    return true;
  }
  bool decl(const ActionDecl& a, const ActionDecl& b) {
    if (!name(a.name, b.name) || !doc(a.doc, b.doc, a, b) ||
        !variables(a.parameters, b.parameters, a, b)) {
      return false;
    }
    if (a.has_external != b.has_external) return fail(a, b, "`external` list");
    if (!variables(a.externals, b.externals, a, b) ||
        !formula_ptr(a.precondition, b.precondition, a, b)) {
      return false;
    }
    if (a.effect.has_value() != b.effect.has_value()) return fail(a, b, "`effect:` section");
    if (a.effect && !block(*a.effect, *b.effect)) return false;
    return value_ptr(a.signal, b.signal, a, b);
  }
  template <class Callable>  // ProcDecl, EventDecl
  bool callable(const Callable& a, const Callable& b) {
    return name(a.name, b.name) && doc(a.doc, b.doc, a, b) &&
           variables(a.parameters, b.parameters, a, b) && block(a.body, b.body);
  }
  bool decl(const ProcDecl& a, const ProcDecl& b) { return callable(a, b); }
  bool decl(const EventDecl& a, const EventDecl& b) { return callable(a, b); }
  bool decl(const SenseDecl& a, const SenseDecl& b) {
    return name(a.name, b.name) && variables(a.parameters, b.parameters, a, b) &&
           variables(a.externals, b.externals, a, b) && formula_ptr(a.condition, b.condition, a, b);
  }
  bool decl(const Statement& a, const Statement& b) { return statement(a, b); }
  bool decl(const IncludeDirective& a, const IncludeDirective& b) {
    return a.path == b.path || fail(a, b, "include path");
  }

  bool item(const Item& a, const Item& b) {
    if (a.node.index() != b.node.index()) {
      return fail(item_range(a), item_range(b), "kind of top-level item");
    }
    return std::visit(
        [&](const auto& x) {
          using T = std::decay_t<decltype(x)>;
          return decl(x, std::get<T>(b.node));
        },
        a.node);
  }

  std::optional<Mismatch> mismatch_;
};

}  // namespace

std::optional<Mismatch> first_difference(const File& a, const File& b) {
  Comparer comparer;
  comparer.file(a, b);
  return comparer.mismatch();
}

bool equal(const File& a, const File& b) { return Comparer().file(a, b); }
bool equal(const Formula& a, const Formula& b) { return Comparer().formula(a, b); }
bool equal(const SetExpr& a, const SetExpr& b) { return Comparer().set(a, b); }
bool equal(const Statement& a, const Statement& b) { return Comparer().statement(a, b); }
bool equal(const Block& a, const Block& b) { return Comparer().block(a, b); }

namespace {

std::string trimmed_lines(std::string_view doc) {
  std::string out;
  size_t start = 0;
  while (true) {
    // Split at every '\n' by hand: std::getline would drop an empty last line ("a\n").
    const size_t end = std::min(doc.find('\n', start), doc.size());
    std::string_view line = doc.substr(start, end - start);
    while (!line.empty() && (line.back() == ' ' || line.back() == '\t' || line.back() == '\r' ||
                             line.back() == '\f' || line.back() == '\v')) {
      line.remove_suffix(1);
    }
    out += line;
    if (end == doc.size()) {
      return out;
    }
    out += '\n';
    start = end + 1;
  }
}

}  // namespace

void trim_doc_comment_lines(File& file) {
  for (Item& item : file.items) {
    std::visit(
        [](auto& node) {
          if constexpr (requires { node.doc; }) {
            node.doc = trimmed_lines(node.doc);
          }
        },
        item.node);
  }
}

}  // namespace yagi::ast
