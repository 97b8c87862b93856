#include "canonical.hpp"

namespace yagi::lint {

namespace {

// Each node is printed with explicit brackets and a kind tag, so different trees can never
// print the same; the text is never shown to anyone.

void atom(const ast::Atom& a, std::string& out) {
  switch (a.kind) {
    case ast::Atom::Kind::kString:
      // Length-prefixed: strings may contain any character, the delimiters included.
      out += "s" + std::to_string(a.text.size()) + ":" + a.text;
      break;
    case ast::Atom::Kind::kVariable:
      out += "$" + a.text + ";";
      break;
    case ast::Atom::Kind::kWildcard:
      out += "_";
      break;
    case ast::Atom::Kind::kUnknown:
      out += "*";
      break;
  }
}

void tuple(const ast::Tuple& t, std::string& out) {
  out += "<";
  for (const ast::Atom& a : t.elements) atom(a, out);
  out += ">";
}

void value(const ast::ValueExpr& v, std::string& out) {
  out += "v(";
  for (const ast::Atom& a : v.parts) atom(a, out);
  out += ")";
}

void set(const ast::SetExpr& s, std::string& out) {
  switch (s.kind) {
    case ast::SetExpr::Kind::kRelation:
      out += "r" + s.relation.text + ";";
      return;
    case ast::SetExpr::Kind::kLiteral:
      out += "{";
      for (const ast::Tuple& t : s.tuples) tuple(t, out);
      out += "}";
      return;
    case ast::SetExpr::Kind::kUnion:
    case ast::SetExpr::Kind::kDifference:
      out += s.kind == ast::SetExpr::Kind::kUnion ? "+(" : "-(";
      if (s.left) set(*s.left, out);
      out += ",";
      if (s.right) set(*s.right, out);
      out += ")";
      return;
  }
}

void formula(const ast::Formula& f, std::string& out) {
  out += "f" + std::to_string(static_cast<int>(f.kind)) + "(";
  if (f.kind == ast::Formula::Kind::kMembership || f.kind == ast::Formula::Kind::kExists ||
      f.kind == ast::Formula::Kind::kAll) {
    tuple(f.pattern, out);
    if (f.source) set(*f.source, out);
  }
  if (f.kind == ast::Formula::Kind::kCompare) {
    out += std::to_string(static_cast<int>(f.op));
    for (const ast::Operand* o : {&f.lhs, &f.rhs}) {
      if (o->value) value(*o->value, out);
      if (o->set) set(*o->set, out);
      out += ",";
    }
  }
  if (f.left) formula(*f.left, out);
  out += ",";
  if (f.right) formula(*f.right, out);
  out += ")";
}

void block(const ast::Block& b, std::string& out);

void statement(const ast::Statement& s, std::string& out) {
  using K = ast::Statement::Kind;
  out += "S" + std::to_string(static_cast<int>(s.kind)) + "(";
  switch (s.kind) {
    case K::kCall:
      out += s.name.text + ";";
      for (const ast::ValueExpr& a : s.arguments) value(a, out);
      break;
    case K::kFluentAssign:
      out += s.name.text + ";" + std::to_string(static_cast<int>(s.assign_op));
      if (s.set_value) set(*s.set_value, out);
      break;
    case K::kVariableAssign:
      out += s.variable.name + ";";
      if (s.value) value(*s.value, out);
      break;
    case K::kQuery:
      out += s.name.text + ";";
      break;
    case K::kForeach:
    case K::kPick:
      tuple(s.pattern, out);
      if (s.source) set(*s.source, out);
      break;
    default:
      break;
  }
  if (s.condition) formula(*s.condition, out);
  block(s.body, out);
  if (s.else_body) {
    out += "else";
    block(*s.else_body, out);
  }
  for (const ast::Block& b : s.branches) block(b, out);
  out += ")";
}

void block(const ast::Block& b, std::string& out) {
  out += "[";
  for (const ast::Statement& s : b.statements) statement(s, out);
  out += "]";
}

}  // namespace

std::string canonical(const ast::Block& b) {
  std::string out;
  block(b, out);
  return out;
}

}  // namespace yagi::lint
