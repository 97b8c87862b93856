// Lowering (yagi/syntax/lower.hpp): the AST shapes, the shorthand desugaring with its original
// ranges, `...` ranges and their E060 diagnostics, doc comments, ids, and robustness on
// broken and random input. Shapes are compared as S-expressions from a small AST dumper
// defined here.

#include <doctest/doctest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "yagi/ast/ast.hpp"
#include "yagi/diagnostics/diagnostic.hpp"
#include "yagi/syntax/lower.hpp"
#include "yagi/syntax/syntax_diagnostics.hpp"
#include "yagi/syntax/syntax_tree.hpp"

namespace fs = std::filesystem;
using namespace yagi;

namespace {

constexpr FileId kFile = 3;

struct Lowered {
  syntax::SyntaxTree tree;
  ast::File file;
  DiagnosticList diagnostics;
  ast::NodeId node_count;

  std::string_view slice(const SourceRange& range) const {
    return std::string_view(tree.text())
        .substr(range.bytes.begin, range.bytes.end - range.bytes.begin);
  }
  uint32_t offset_of(std::string_view needle, size_t nth = 0) const {
    size_t at = tree.text().find(needle);
    while (nth-- > 0 && at != std::string::npos) at = tree.text().find(needle, at + 1);
    REQUIRE(at != std::string::npos);
    return static_cast<uint32_t>(at);
  }
};

Lowered lower_text(std::string text) {
  auto tree = syntax::SyntaxTree::parse(std::move(text));
  syntax::NodeIdAllocator ids;
  DiagnosticList diagnostics;
  ast::File file = syntax::lower(tree, kFile, ids, diagnostics);
  return Lowered{std::move(tree), std::move(file), std::move(diagnostics), ids.count()};
}

template <class T>
const T& only(const ast::File& file) {
  REQUIRE(file.items.size() == 1);
  REQUIRE(std::holds_alternative<T>(file.items[0].node));
  return std::get<T>(file.items[0].node);
}

// ------------------------------------------------------------------ AST dumper

class Dumper {
 public:
  static std::string file(const ast::File& f) {
    std::string out;
    for (const auto& item : f.items) {
      if (!out.empty()) out += ' ';
      out += std::visit([](const auto& node) { return Dumper::of(node); }, item.node);
    }
    return out;
  }

  static std::string of(const ast::Atom& a) {
    switch (a.kind) {
      case ast::Atom::Kind::kString:
        return "\"" + a.text + "\"";
      case ast::Atom::Kind::kVariable:
        return "$" + a.text;
      case ast::Atom::Kind::kWildcard:
        return "_";
      case ast::Atom::Kind::kUnknown:
        return "*";
    }
    return "?";
  }

  static std::string of(const ast::ValueExpr* v) { return v ? of(*v) : "null"; }
  static std::string of(const ast::ValueExpr& v) {
    if (v.parts.size() == 1) return of(v.parts[0]);
    std::string out = "(cat";
    for (const auto& p : v.parts) out += " " + of(p);
    return out + ")";
  }

  static std::string of(const ast::Tuple& t) {
    std::string inner;
    for (const auto& e : t.elements) inner += (inner.empty() ? "" : " ") + of(e);
    return t.bare_value ? "(bare " + inner + ")" : "<" + inner + ">";
  }

  static std::string of(const ast::SetExpr* s) {
    if (s == nullptr) return "null";
    switch (s->kind) {
      case ast::SetExpr::Kind::kRelation:
        return s->relation.text;
      case ast::SetExpr::Kind::kLiteral: {
        if (s->from_tuple) return "(tuple-set " + of(s->tuples.at(0)) + ")";
        std::string inner;
        for (const auto& t : s->tuples) inner += (inner.empty() ? "" : " ") + of(t);
        return "{" + inner + "}";
      }
      case ast::SetExpr::Kind::kUnion:
        return "(+ " + of(s->left.get()) + " " + of(s->right.get()) + ")";
      case ast::SetExpr::Kind::kDifference:
        return "(- " + of(s->left.get()) + " " + of(s->right.get()) + ")";
    }
    return "?";
  }

  static std::string of(const ast::Operand& o) {
    return o.is_set() ? of(o.set.get()) : of(o.value.get());
  }

  static std::string of(const ast::Formula* f) {
    if (f == nullptr) return "null";
    std::string core = core_of(*f);
    return f->parentheses ? "(p" + std::to_string(f->parentheses) + " " + core + ")" : core;
  }

  static std::string of(const ast::Block& b) {
    std::string out = "(block";
    for (const auto& s : b.statements) out += " " + of(s);
    return out + ")";
  }

  static std::string of(const ast::Statement& s) {
    using K = ast::Statement::Kind;
    switch (s.kind) {
      case K::kCall: {
        std::string out = "(call " + s.name.text;
        for (const auto& a : s.arguments) out += " " + of(a);
        return out + ")";
      }
      case K::kFluentAssign:
        return "(assign " + s.name.text + " " + assign_op(s.assign_op) + " " +
               of(s.set_value.get()) + ")";
      case K::kVariableAssign:
        return "(let $" + s.variable.name + " " + of(s.value.get()) + ")";
      case K::kQuery:
        return "(query " + s.name.text + ")";
      case K::kTest:
        return "(test " + of(s.condition.get()) + ")";
      case K::kIf:
        return "(if " + of(s.condition.get()) + " " + of(s.body) +
               (s.else_body ? " " + of(*s.else_body) : "") + ")";
      case K::kWhile:
        return "(while " + of(s.condition.get()) + " " + of(s.body) + ")";
      case K::kForeach:
        return "(foreach " + of(s.pattern) + " " + of(s.source.get()) + " " + of(s.body) + ")";
      case K::kPick:
        return "(pick " + of(s.pattern) + " " + of(s.source.get()) + " " + of(s.body) + ")";
      case K::kChoose: {
        std::string out = "(choose";
        for (const auto& b : s.branches) out += " " + of(b);
        return out + ")";
      }
      case K::kSearch:
        return "(search " + of(s.body) + ")";
      case K::kEmpty:
        return ";";
    }
    return "?";
  }

  static std::string of(const ast::Domain& d) {
    if (d.is_string) return "[String]";
    std::string inner;
    for (const auto& v : d.values) {
      inner +=
          (inner.empty() ? "" : " ") + std::string(v.from_range ? "~" : "") + "\"" + v.text + "\"";
    }
    return "[" + inner + "]";
  }

  static std::string of(const ast::RelationDecl& r) {
    std::string out = std::string(r.is_fact ? "(fact " : "(fluent ") + r.name.text;
    for (const auto& c : r.columns) out += " " + of(c);
    return out + ")";
  }

  static std::string of(const ast::ActionDecl& a) {
    std::string out = "(action " + a.name.text + " " + vars(a.parameters);
    if (a.has_external) out += " external " + vars(a.externals);
    if (a.precondition) out += " pre " + of(a.precondition.get());
    if (a.effect) out += " effect " + of(*a.effect);
    if (a.signal) out += " signal " + of(a.signal.get());
    return out + ")";
  }

  static std::string of(const ast::ProcDecl& p) {
    return "(proc " + p.name.text + " " + vars(p.parameters) + " " + of(p.body) + ")";
  }
  static std::string of(const ast::EventDecl& e) {
    return "(event " + e.name.text + " " + vars(e.parameters) + " " + of(e.body) + ")";
  }
  static std::string of(const ast::SenseDecl& s) {
    return "(sense " + s.name.text + " " + vars(s.parameters) + " external " + vars(s.externals) +
           " " + of(s.condition.get()) + ")";
  }
  static std::string of(const ast::IncludeDirective& i) { return "(include \"" + i.path + "\")"; }

 private:
  static std::string vars(const std::vector<ast::Variable>& vs) {
    std::string inner;
    for (const auto& v : vs) inner += (inner.empty() ? "$" : " $") + v.name;
    return "(" + inner + ")";
  }

  static const char* assign_op(ast::AssignOp op) {
    switch (op) {
      case ast::AssignOp::kAssign:
        return "=";
      case ast::AssignOp::kAdd:
        return "+=";
      case ast::AssignOp::kRemove:
        return "-=";
    }
    return "?";
  }

  static const char* compare_op(ast::CompareOp op) {
    switch (op) {
      case ast::CompareOp::kEq:
        return "==";
      case ast::CompareOp::kNe:
        return "!=";
      case ast::CompareOp::kLt:
        return "<";
      case ast::CompareOp::kLe:
        return "<=";
      case ast::CompareOp::kGt:
        return ">";
      case ast::CompareOp::kGe:
        return ">=";
    }
    return "?";
  }

  static std::string core_of(const ast::Formula& f) {
    using K = ast::Formula::Kind;
    switch (f.kind) {
      case K::kTrue:
        return "true";
      case K::kFalse:
        return "false";
      case K::kMembership:
        return "(in " + of(f.pattern) + " " + of(f.source.get()) + ")";
      case K::kCompare:
        return std::string("(") + compare_op(f.op) + " " + of(f.lhs) + " " + of(f.rhs) + ")";
      case K::kNot:
        return "(not " + of(f.left.get()) + ")";
      case K::kAnd:
        return "(and " + of(f.left.get()) + " " + of(f.right.get()) + ")";
      case K::kOr:
        return "(or " + of(f.left.get()) + " " + of(f.right.get()) + ")";
      case K::kImplies:
        return "(implies " + of(f.left.get()) + " " + of(f.right.get()) + ")";
      case K::kExists:
      case K::kAll:
        return std::string(f.kind == K::kExists ? "(exists " : "(all ") + of(f.pattern) + " " +
               of(f.source.get()) + (f.left ? " " + of(f.left.get()) : "") + ")";
    }
    return "?";
  }
};

// ------------------------------------------------------------------ invariant checker

/// Walks a lowered file and checks what must hold for every tree: ids non-zero, unique and
/// dense (1..node_count), ranges in the file and inside the text, Operand never empty. With
/// `complete` (an error-free tree) it also checks that every pointer a kind needs is set.
class Checker {
 public:
  Checker(const Lowered& lowered, bool complete) : lowered_(lowered), complete_(complete) {}

  void run() {
    for (const auto& item : lowered_.file.items) {
      std::visit([this](const auto& node) { visit(node); }, item.node);
    }
    CHECK(lowered_.file.id == kFile);
    CHECK(ids_.size() == lowered_.node_count);
    if (!ids_.empty()) {
      CHECK(*ids_.begin() == 1);
      CHECK(*ids_.rbegin() == lowered_.node_count);
    }
  }

 private:
  void node(const ast::Node& n) {
    CHECK(n.id != ast::kNoNode);
    CHECK(ids_.insert(n.id).second);
    range(n.range);
  }
  void range(const SourceRange& r) {
    CHECK(r.file == kFile);
    CHECK(r.bytes.begin <= r.bytes.end);
    CHECK(r.bytes.end <= lowered_.tree.text().size());
  }
  void need(bool ok) {
    if (complete_) CHECK(ok);
  }

  void visit(const ast::Name& n) {
    node(n);
    need(!n.text.empty());
  }
  void visit(const ast::Variable& v) {
    node(v);
    need(!v.name.empty());
  }
  void visit(const ast::Atom& a) { node(a); }
  void visit(const ast::ValueExpr& v) {
    node(v);
    need(!v.parts.empty());
    for (const auto& p : v.parts) {
      visit(p);
      CHECK((p.kind == ast::Atom::Kind::kString || p.kind == ast::Atom::Kind::kVariable));
    }
  }
  void visit(const ast::Tuple& t) {
    node(t);
    if (t.bare_value) need(t.elements.size() == 1);
    for (const auto& e : t.elements) visit(e);
  }
  template <class T>
  void visit_ptr(const std::unique_ptr<T>& p) {
    need(p != nullptr);
    if (p) visit(*p);
  }
  void visit(const ast::SetExpr& s) {
    node(s);
    switch (s.kind) {
      case ast::SetExpr::Kind::kRelation:
        visit(s.relation);
        break;
      case ast::SetExpr::Kind::kLiteral:
        if (s.from_tuple) CHECK(s.tuples.size() == 1);
        for (const auto& t : s.tuples) visit(t);
        break;
      default:
        visit_ptr(s.left);
        visit_ptr(s.right);
    }
  }
  void visit(const ast::Operand& o) {
    REQUIRE((o.set != nullptr || o.value != nullptr));
    CHECK((o.set == nullptr || o.value == nullptr));
    range(o.range());
    if (o.set) visit(*o.set);
    if (o.value) visit(*o.value);
  }
  void visit(const ast::Formula& f) {
    using K = ast::Formula::Kind;
    node(f);
    switch (f.kind) {
      case K::kTrue:
      case K::kFalse:
        break;
      case K::kMembership:
        visit(f.pattern);
        visit_ptr(f.source);
        break;
      case K::kExists:
      case K::kAll:
        visit(f.pattern);
        visit_ptr(f.source);
        if (f.left) visit(*f.left);
        break;
      case K::kCompare:
        visit(f.lhs);
        visit(f.rhs);
        break;
      case K::kNot:
        visit_ptr(f.left);
        break;
      default:
        visit_ptr(f.left);
        visit_ptr(f.right);
    }
  }
  void visit(const ast::Block& b) {
    node(b);
    need(!b.statements.empty());
    for (const auto& s : b.statements) visit(s);
  }
  void visit(const ast::Statement& s) {
    using K = ast::Statement::Kind;
    node(s);
    range(s.keyword);
    switch (s.kind) {
      case K::kCall:
        visit(s.name);
        for (const auto& a : s.arguments) visit(a);
        break;
      case K::kFluentAssign:
        visit(s.name);
        visit_ptr(s.set_value);
        break;
      case K::kVariableAssign:
        visit(s.variable);
        visit_ptr(s.value);
        break;
      case K::kQuery:
        visit(s.name);
        break;
      case K::kTest:
        visit_ptr(s.condition);
        break;
      case K::kIf:
        visit_ptr(s.condition);
        visit(s.body);
        if (s.else_body) visit(*s.else_body);
        break;
      case K::kWhile:
        visit_ptr(s.condition);
        visit(s.body);
        break;
      case K::kForeach:
      case K::kPick:
        visit(s.pattern);
        visit_ptr(s.source);
        visit(s.body);
        break;
      case K::kChoose:
        need(s.branches.size() >= 2);
        for (const auto& b : s.branches) visit(b);
        break;
      case K::kSearch:
        visit(s.body);
        break;
      case K::kEmpty:
        break;
    }
  }
  void visit(const ast::Domain& d) {
    node(d);
    for (const auto& v : d.values) range(v.range);
  }
  void visit(const ast::RelationDecl& r) {
    node(r);
    visit(r.name);
    for (const auto& c : r.columns) visit(c);
  }
  void visit(const ast::ActionDecl& a) {
    node(a);
    visit(a.name);
    for (const auto& v : a.parameters) visit(v);
    for (const auto& v : a.externals) visit(v);
    if (a.precondition) visit(*a.precondition);
    if (a.effect) visit(*a.effect);
    if (a.signal) visit(*a.signal);
  }
  template <class Decl>
  void visit_callable(const Decl& d) {
    node(d);
    visit(d.name);
    for (const auto& v : d.parameters) visit(v);
    visit(d.body);
  }
  void visit(const ast::ProcDecl& p) { visit_callable(p); }
  void visit(const ast::EventDecl& e) { visit_callable(e); }
  void visit(const ast::SenseDecl& s) {
    node(s);
    visit(s.name);
    for (const auto& v : s.parameters) visit(v);
    for (const auto& v : s.externals) visit(v);
    visit_ptr(s.condition);
  }
  void visit(const ast::IncludeDirective& i) {
    node(i);
    CHECK(i.resolved == kNoFile);
  }

  const Lowered& lowered_;
  bool complete_;
  std::set<ast::NodeId> ids_;
};

bool has_missing_closer(TSNode node) {
  if (std::string_view(ts_node_type(node)) == "missing_closer") return true;
  const uint32_t count = ts_node_child_count(node);
  for (uint32_t i = 0; i < count; ++i) {
    if (has_missing_closer(ts_node_child(node, i))) return true;
  }
  return false;
}

/// No syntax error at all, including those tree-sitter does not count (unclosed constructs,
/// missing operands, empty blocks): exactly what the syntax diagnostics say.
bool is_clean(const Lowered& lowered) {
  yagi::SourceManager sources;
  const auto id = sources.add("t.y", std::string(lowered.tree.text()));
  yagi::DiagnosticList diagnostics;
  yagi::syntax::syntax_diagnostics(lowered.tree, sources.file(id), diagnostics);
  return diagnostics.empty();
}

/// Lowers `text` and checks the invariants; complete ones if the parse has no error at all.
Lowered lower_and_check(std::string text) {
  Lowered lowered = lower_text(std::move(text));
  const bool clean = is_clean(lowered) && !has_missing_closer(lowered.tree.root());
  Checker(lowered, clean).run();
  return lowered;
}

/// Lowers `text` and checks only the invariants that hold for every tree.
Lowered lower_leniently(std::string text) {
  Lowered lowered = lower_text(std::move(text));
  Checker(lowered, /*complete=*/false).run();
  return lowered;
}

std::string dump(const std::string& text) {
  const Lowered lowered = lower_and_check(text);
  CHECK(lowered.diagnostics.empty());
  return Dumper::file(lowered.file);
}

struct ShapeCase {
  const char* source;
  const char* expected;
};

void check_shapes(const std::vector<ShapeCase>& cases) {
  for (const auto& c : cases) {
    CAPTURE(c.source);
    const Lowered lowered = lower_and_check(c.source);
    CHECK_FALSE(lowered.tree.has_errors());
    CHECK(lowered.diagnostics.empty());
    CHECK(Dumper::file(lowered.file) == c.expected);
  }
}

// ------------------------------------------------------------------ files

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

std::vector<fs::path> files_under(const fs::path& dir, const std::vector<std::string>& exts) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (entry.is_regular_file() &&
        std::find(exts.begin(), exts.end(), entry.path().extension().string()) != exts.end()) {
      files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

bool is_rule(const std::string& line, char ch) {
  return line.size() >= 3 &&
         std::all_of(line.begin(), line.end(), [ch](char c) { return c == ch; });
}

/// The inputs of a tree-sitter corpus file (between the `===` header and the `---` rule).
std::vector<std::string> corpus_inputs(const fs::path& path) {
  std::vector<std::string> lines;
  std::istringstream in(slurp(path));
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  std::vector<std::string> inputs;
  size_t i = 0;
  while (i < lines.size()) {
    if (!is_rule(lines[i++], '=')) continue;
    while (i < lines.size() && !is_rule(lines[i], '=')) ++i;  // name and attributes
    ++i;
    std::string input;
    while (i < lines.size() && !is_rule(lines[i], '-')) input += lines[i++] + "\n";
    inputs.push_back(input);
    while (i < lines.size() && !is_rule(lines[i], '=')) ++i;  // the expected tree
  }
  return inputs;
}

}  // namespace

// ====================================================================== shorthand desugaring

TEST_CASE("lower: shorthand forms desugar to canonical sets") {
  check_shapes({
      {"F = {\"a\", $x, <\"b\", _>};", "(assign F = {(bare \"a\") (bare $x) <\"b\" _>})"},
      {"F = {};", "(assign F = {})"},
      {"F += <\"a\">;", "(assign F += (tuple-set <\"a\">))"},
      {"F -= <\"a\", $y>;", "(assign F -= (tuple-set <\"a\" $y>))"},
      {"F = <>;", "(assign F = (tuple-set <>))"},
      {"F = G + <\"a\"> - {\"b\"};", "(assign F = (- (+ G (tuple-set <\"a\">)) {(bare \"b\")}))"},
      {"F = <\"a\"> + G;", "(assign F = (+ (tuple-set <\"a\">) G))"},
      {"test F == <\"a\">;", "(test (== F (tuple-set <\"a\">)))"},
      {"test <\"a\"> != F;", "(test (!= (tuple-set <\"a\">) F))"},
      {"test F <= {\"a\", <\"b\">};", "(test (<= F {(bare \"a\") <\"b\">}))"},
      {"foreach <$x> in <\"a\"> + F do G; end for",
       "(foreach <$x> (+ (tuple-set <\"a\">) F) (block (query G)))"},
  });
}

TEST_CASE("lower: a bare value keeps its range and gets its own ids") {
  const Lowered l = lower_and_check("F = {\"a\", $x};");
  const auto& s = only<ast::Statement>(l.file);
  REQUIRE(s.set_value);
  REQUIRE(s.set_value->tuples.size() == 2);
  for (size_t i = 0; i < 2; ++i) {
    const ast::Tuple& t = s.set_value->tuples[i];
    CHECK(t.bare_value);
    REQUIRE(t.elements.size() == 1);
    CHECK(l.slice(t.range) == (i == 0 ? "\"a\"" : "$x"));
    CHECK(t.elements[0].range == t.range);
    CHECK(t.elements[0].id != t.id);
  }
  CHECK(s.set_value->tuples[1].elements[0].kind == ast::Atom::Kind::kVariable);
  CHECK(s.set_value->tuples[1].elements[0].text == "x");
  CHECK_FALSE(s.set_value->from_tuple);
  CHECK(l.slice(s.set_value->range) == "{\"a\", $x}");
}

TEST_CASE("lower: a tuple in set position keeps its range") {
  const char* sources[] = {"F += <\"a\">;", "F = G + <\"a\">;", "test F == <\"a\">;"};
  for (const char* source : sources) {
    CAPTURE(source);
    const Lowered l = lower_and_check(source);
    const auto& s = only<ast::Statement>(l.file);
    const ast::SetExpr* set = nullptr;
    if (s.kind == ast::Statement::Kind::kTest) {
      REQUIRE(s.condition);
      set = s.condition->rhs.set.get();
    } else if (s.set_value->kind == ast::SetExpr::Kind::kUnion) {
      set = s.set_value->right.get();
    } else {
      set = s.set_value.get();
    }
    REQUIRE(set != nullptr);
    CHECK(set->kind == ast::SetExpr::Kind::kLiteral);
    CHECK(set->from_tuple);
    REQUIRE(set->tuples.size() == 1);
    CHECK_FALSE(set->tuples[0].bare_value);
    CHECK(l.slice(set->range) == "<\"a\">");
    CHECK(set->tuples[0].range == set->range);
    CHECK(set->tuples[0].id != set->id);
  }
}

TEST_CASE("lower: `...` ranges expand in finite domains") {
  check_shapes({
      {"fluent f[{\"M1\", ..., \"M4\"}];", "(fluent f [\"M1\" ~\"M2\" ~\"M3\" \"M4\"])"},
      {"fluent f[{\"M1\", ..., \"M2\"}];", "(fluent f [\"M1\" \"M2\"])"},
      {"fluent f[{\"M0\", ..., \"M3\"}];", "(fluent f [\"M0\" ~\"M1\" ~\"M2\" \"M3\"])"},
      {"fluent f[{\"M8\", ..., \"M11\"}];", "(fluent f [\"M8\" ~\"M9\" ~\"M10\" \"M11\"])"},
      // Padded to the start's width; longer suffixes are not cut.
      {"fluent f[{\"M01\", ..., \"M10\"}];",
       "(fluent f [\"M01\" ~\"M02\" ~\"M03\" ~\"M04\" ~\"M05\" ~\"M06\" ~\"M07\" ~\"M08\" ~\"M09\" "
       "\"M10\"])"},
      {"fluent f[{\"M01\", ..., \"M04\"}];", "(fluent f [\"M01\" ~\"M02\" ~\"M03\" \"M04\"])"},
      {"fluent f[{\"M08\", ..., \"M11\"}];", "(fluent f [\"M08\" ~\"M09\" ~\"M10\" \"M11\"])"},
      // No prefix: the whole value is the number.
      {"fluent f[{\"9\", ..., \"12\"}];", "(fluent f [\"9\" ~\"10\" ~\"11\" \"12\"])"},
      {"fluent f[{\"007\", ..., \"010\"}];", "(fluent f [\"007\" ~\"008\" ~\"009\" \"010\"])"},
      // Only the trailing digits count; the prefix may contain digits.
      {"fluent f[{\"a1b1\", ..., \"a1b3\"}];", "(fluent f [\"a1b1\" ~\"a1b2\" \"a1b3\"])"},
      // Beyond 64 bits, without overflow.
      {"fluent f[{\"X99999999999999999998\", ..., \"X100000000000000000001\"}];",
       "(fluent f [\"X99999999999999999998\" ~\"X99999999999999999999\" "
       "~\"X100000000000000000000\" \"X100000000000000000001\"])"},
      {"fact f[{\"M1\", ..., \"M3\", \"R1\", \"R2\", ..., \"R4\"}][String];",
       "(fact f [\"M1\" ~\"M2\" \"M3\" \"R1\" \"R2\" ~\"R3\" \"R4\"] [String])"},
  });
}

TEST_CASE("lower: a padded range pads only up to the start's width") {
  // M098, then M099..M1000 generated (padded to width 3 until they are longer), then M1001.
  const Lowered l = lower_and_check("fluent f[{\"M098\", ..., \"M1001\"}];");
  const auto& r = only<ast::RelationDecl>(l.file);
  REQUIRE(r.columns.size() == 1);
  const auto& values = r.columns[0].values;
  REQUIRE(values.size() == 2 + (1000 - 99 + 1));
  CHECK(values[1].text == "M099");
  CHECK(values[2].text == "M100");
  CHECK(values[values.size() - 2].text == "M1000");
  CHECK(l.diagnostics.empty());
}

TEST_CASE("lower: generated values carry the range of the `...` token") {
  const Lowered l = lower_and_check("fluent f[{\"Pk1\", ..., \"Pk20\", \"R\"}];");
  const auto& r = only<ast::RelationDecl>(l.file);
  REQUIRE(r.columns.size() == 1);
  const auto& d = r.columns[0];
  CHECK_FALSE(d.is_string);
  REQUIRE(d.values.size() == 21);
  CHECK(l.slice(d.range) == "[{\"Pk1\", ..., \"Pk20\", \"R\"}]");
  CHECK(l.slice(d.values[0].range) == "\"Pk1\"");
  CHECK_FALSE(d.values[0].from_range);
  for (size_t i = 1; i <= 18; ++i) {
    CHECK(d.values[i].text == "Pk" + std::to_string(i + 1));
    CHECK(d.values[i].from_range);
    CHECK(l.slice(d.values[i].range) == "...");
  }
  CHECK(l.slice(d.values[19].range) == "\"Pk20\"");
  CHECK_FALSE(d.values[19].from_range);
  CHECK(d.values[20].text == "R");
}

TEST_CASE("lower: every malformed `...` is E060 with a precise message") {
  struct Case {
    const char* domain;
    const char* message;
    const char* range;  // the text the diagnostic points at
    size_t nth = 0;     // which occurrence of `range`
    std::vector<std::string> values;
  };
  const std::vector<Case> cases = {
      {"{..., \"M3\"}", "`...` needs a value on both sides", "...", 0, {"M3"}},
      {"{\"M1\", ...}", "`...` needs a value on both sides", "...", 0, {"M1"}},
      {"{...}", "`...` needs a value on both sides", "...", 0, {}},
      {"{\"M1\", ..., ..., \"M5\"}",
       "two `...` in a row: each `...` needs a value on both sides",
       "...",
       1,
       {"M1", "M5"}},
      {"{\"M1\", ..., \"R3\"}",
       "range endpoints \"M1\" and \"R3\" have different prefixes",
       "\"M1\", ..., \"R3\"",
       0,
       {"M1", "R3"}},
      {"{\"m1\", ..., \"M3\"}",
       "range endpoints \"m1\" and \"M3\" have different prefixes",
       "\"m1\", ..., \"M3\"",
       0,
       {"m1", "M3"}},
      {"{\"Ma\", ..., \"M3\"}",
       "range start \"Ma\" does not end in a decimal number",
       "\"Ma\", ..., \"M3\"",
       0,
       {"Ma", "M3"}},
      {"{\"M1\", ..., \"Mb\"}",
       "range end \"Mb\" does not end in a decimal number",
       "\"M1\", ..., \"Mb\"",
       0,
       {"M1", "Mb"}},
      {"{\"\", ..., \"3\"}",
       "range start \"\" does not end in a decimal number",
       "\"\", ..., \"3\"",
       0,
       {"", "3"}},
      {"{\"M5\", ..., \"M2\"}",
       "range \"M5\", ..., \"M2\" is empty: the end must be greater than the start",
       "\"M5\", ..., \"M2\"",
       0,
       {"M5", "M2"}},
      {"{\"M5\", ..., \"M5\"}",
       "range \"M5\", ..., \"M5\" is empty: the end must be greater than the start",
       "\"M5\", ..., \"M5\"",
       0,
       {"M5", "M5"}},
      {"{\"M05\", ..., \"M5\"}",
       "range \"M05\", ..., \"M5\" is empty: the end must be greater than the start",
       "\"M05\", ..., \"M5\"",
       0,
       {"M05", "M5"}},
      {"{\"M1\", ..., \"M1000000\"}",
       "range \"M1\", ..., \"M1000000\" is too large: more than 100000 values",
       "\"M1\", ..., \"M1000000\"",
       0,
       {"M1", "M1000000"}},
  };
  for (const auto& c : cases) {
    CAPTURE(c.domain);
    const Lowered l = lower_and_check(std::string("fluent f[") + c.domain + "];");
    CHECK_FALSE(l.tree.has_errors());
    REQUIRE(l.diagnostics.size() == 1);
    const Diagnostic& d = l.diagnostics.all()[0];
    CHECK(d.code == "E060");
    CHECK(d.severity == Severity::kError);
    CHECK(d.message == c.message);
    CHECK(d.range.file == kFile);
    CHECK(l.slice(d.range) == c.range);
    CHECK(d.range.bytes.begin == l.offset_of(c.range, c.nth));
    const auto& r = only<ast::RelationDecl>(l.file);
    REQUIRE(r.columns.size() == 1);
    std::vector<std::string> values;
    for (const auto& v : r.columns[0].values) values.push_back(v.text);
    CHECK(values == c.values);
  }
}

TEST_CASE("lower: each malformed `...` is reported") {
  const Lowered l = lower_and_check("fluent f[{..., \"a\", ..., ..., ..., \"b\"}][{\"x\", ...}];");
  CHECK(l.diagnostics.size() == 4);
  for (const auto& d : l.diagnostics.all()) CHECK(d.code == "E060");
}

// ====================================================================== values

TEST_CASE("lower: string values are the text between the quotes, without escapes") {
  check_shapes({
      {"greet(\"a b\", \"\", $who, \"x\\\\n\");", "(call greet \"a b\" \"\" $who \"x\\\\n\")"},
      {"greet(\"line\none\");", "(call greet \"line\none\")"},
      {"$x = \"a\" + $y + \"c\" + $z;", "(let $x (cat \"a\" $y \"c\" $z))"},
      {"@include \"lib/domain.y\";", "(include \"lib/domain.y\")"},
  });
}

TEST_CASE("lower: an unterminated string lowers to the text after its quote") {
  struct Case {
    const char* source;
    const char* value;
  };
  // The string ends at its line's end, so the `);` on the next line completes the call.
  const Case cases[] = {{"greet(\"abc\n);", "abc"}, {"greet(\"\n);", ""}};
  for (const auto& c : cases) {
    CAPTURE(c.source);
    const Lowered l = lower_and_check(c.source);
    CHECK(l.diagnostics.empty());  // syntax_diagnostics() reports it, not lowering
    const auto& s = only<ast::Statement>(l.file);
    REQUIRE(s.arguments.size() == 1);
    REQUIRE(s.arguments[0].parts.size() == 1);
    CHECK(s.arguments[0].parts[0].text == c.value);
  }
  const Lowered l = lower_and_check("@include \"lib.y\n;");
  CHECK(only<ast::IncludeDirective>(l.file).path == "lib.y");
}

// ====================================================================== formulas

TEST_CASE("lower: formula precedence and associativity") {
  check_shapes({
      {"test true and false or true;", "(test (or (and true false) true))"},
      {"test true or false and true;", "(test (or true (and false true)))"},
      {"test true and false and true;", "(test (and (and true false) true))"},
      {"test true or false or true;", "(test (or (or true false) true))"},
      {"test not true and false;", "(test (and (not true) false))"},
      {"test not not true;", "(test (not (not true)))"},
      {"test true implies false implies true;", "(test (implies true (implies false true)))"},
      {"test true or false implies true and false;",
       "(test (implies (or true false) (and true false)))"},
      {"test exists <$x> in F such true and false;", "(test (exists <$x> F (and true false)))"},
      {"test exists <$x> in F such true or false implies true;",
       "(test (exists <$x> F (implies (or true false) true)))"},
      {"test true and exists <$x> in F such false or true;",
       "(test (and true (exists <$x> F (or false true))))"},
      {"test (exists <$x> in F) and true;", "(test (and (p1 (exists <$x> F)) true))"},
      {"test all <$x, _> in F;", "(test (all <$x _> F))"},
      {"test all <$x> in F such exists <$y> in G such $x == $y;",
       "(test (all <$x> F (exists <$y> G (== $x $y))))"},
      {"test ((true));", "(test (p2 true))"},
      {"test not (true);", "(test (not (p1 true)))"},
      {"test (true and (false or true));", "(test (p1 (and true (p1 (or false true)))))"},
      {"test <\"a\", $x, _, *> in F;", "(test (in <\"a\" $x _ *> F))"},
      {"test <> in F + G;", "(test (in <> (+ F G)))"},
  });
}

TEST_CASE("lower: comparison operators and operands") {
  check_shapes({
      {"test $x == \"a\";", "(test (== $x \"a\"))"},
      {"test $x != \"a\";", "(test (!= $x \"a\"))"},
      {"test $x < \"10\";", "(test (< $x \"10\"))"},
      {"test $x <= \"10\";", "(test (<= $x \"10\"))"},
      {"test $x > \"10\";", "(test (> $x \"10\"))"},
      {"test $x >= \"10\";", "(test (>= $x \"10\"))"},
      {"test $x + \"a\" == \"b\" + $y + $z;", "(test (== (cat $x \"a\") (cat \"b\" $y $z)))"},
      {"test F == {};", "(test (== F {}))"},
      {"test F < G + H - {\"a\"};", "(test (< F (- (+ G H) {(bare \"a\")})))"},
  });
  const Lowered l = lower_and_check("test $x + \"a\" == F;");
  const auto& f = *only<ast::Statement>(l.file).condition;
  CHECK_FALSE(f.lhs.is_set());
  CHECK(f.rhs.is_set());
  CHECK(l.slice(f.lhs.range()) == "$x + \"a\"");
  CHECK(l.slice(f.rhs.range()) == "F");
}

TEST_CASE("lower: formula ranges; parentheses keep the inner formula's range") {
  const Lowered l = lower_and_check("test ((true and false)) or not (F == G);");
  const auto& f = *only<ast::Statement>(l.file).condition;
  CHECK(l.slice(f.range) == "((true and false)) or not (F == G)");
  REQUIRE(f.left);
  CHECK(f.left->parentheses == 2);
  CHECK(l.slice(f.left->range) == "true and false");
  REQUIRE(f.right);
  CHECK(f.right->parentheses == 0);
  CHECK(l.slice(f.right->range) == "not (F == G)");
  REQUIRE(f.right->left);
  CHECK(f.right->left->parentheses == 1);
  CHECK(l.slice(f.right->left->range) == "F == G");
}

// ====================================================================== statements

TEST_CASE("lower: every statement kind, with its keyword range") {
  struct Case {
    const char* source;
    const char* expected;
    const char* keyword;
  };
  const Case cases[] = {
      {"goto(\"M1\", $x + \"a\");", "(call goto \"M1\" (cat $x \"a\"))", "goto"},
      {"stop();", "(call stop)", "stop"},
      {"F = G;", "(assign F = G)", "F"},
      {"F += G;", "(assign F += G)", "F"},
      {"F -= G;", "(assign F -= G)", "F"},
      {"$x = \"a\";", "(let $x \"a\")", "$x"},
      {"F;", "(query F)", "F"},
      {"test true;", "(test true)", "test"},
      {"if true then F; end if", "(if true (block (query F)))", "if"},
      {"if (true) then F; G; else H; end if",
       "(if (p1 true) (block (query F) (query G)) (block (query H)))", "if"},
      {"while false do F; end while", "(while false (block (query F)))", "while"},
      {"foreach <$x, _> in F do G; end for", "(foreach <$x _> F (block (query G)))", "foreach"},
      {"pick <$x> from F such G; end pick", "(pick <$x> F (block (query G)))", "pick"},
      {"choose F; or G; H; or K; end choose",
       "(choose (block (query F)) (block (query G) (query H)) (block (query K)))", "choose"},
      {"search a(); b(); end search", "(search (block (call a) (call b)))", "search"},
      {";", ";", ";"},
  };
  for (const auto& c : cases) {
    CAPTURE(c.source);
    const Lowered l = lower_and_check(c.source);
    CHECK_FALSE(l.tree.has_errors());
    CHECK(Dumper::file(l.file) == c.expected);
    const auto& s = only<ast::Statement>(l.file);
    CHECK(l.slice(s.keyword) == c.keyword);
    CHECK(s.keyword.bytes.begin == 0);
    CHECK(l.slice(s.range) == c.source);
  }
}

TEST_CASE("lower: nested statements and block ranges") {
  const Lowered l = lower_and_check(
      "while true do\n  if false then ; else foreach <$x> in F do G; end for end if\nend while");
  CHECK(Dumper::file(l.file) ==
        "(while true (block (if false (block ;) (block (foreach <$x> F (block (query G)))))))");
  const auto& w = only<ast::Statement>(l.file);
  CHECK(l.slice(w.body.range).substr(0, 2) == "if");
  const auto& inner = w.body.statements.at(0);
  CHECK(l.slice(inner.keyword) == "if");
  REQUIRE(inner.else_body);
  CHECK(l.slice(inner.else_body->range) == "foreach <$x> in F do G; end for");
}

// ====================================================================== declarations

TEST_CASE("lower: every declaration kind") {
  check_shapes({
      {"fluent door_open;", "(fluent door_open)"},
      {"fluent at[String][{\"a\", \"b\"}];", "(fluent at [String] [\"a\" \"b\"])"},
      {"fact order[{\"x\"}];", "(fact order [\"x\"])"},
      {"action stop() end action", "(action stop ())"},
      {"action goto($place) external ($status)\n"
       "precondition: not (<$place> in at);\n"
       "effect: at = {<$place>}; $y = $status;\n"
       "signal: \"goto \" + $place;\n"
       "end action",
       "(action goto ($place) external ($status) pre (not (p1 (in <$place> at))) "
       "effect (block (assign at = {<$place>}) (let $y $status)) signal (cat \"goto \" $place))"},
      {"action a($x, $y) signal: $x; end action", "(action a ($x $y) signal $x)"},
      {"action a() external () signal: \"s\"; end action",
       "(action a () external () signal \"s\")"},
      {"action a() precondition: true; end action", "(action a () pre true)"},
      {"action a() effect: F; end action", "(action a () effect (block (query F)))"},
      {"proc main($a) a($a); b(); end proc", "(proc main ($a) (block (call a $a) (call b)))"},
      {"exogenous-event phase($p) F = {$p}; end exogenous-event",
       "(event phase ($p) (block (assign F = {(bare $p)})))"},
      {"exogenous-event tick() F; end exogenous-event", "(event tick () (block (query F)))"},
      {"sense s($x) external ($y) $x == $y end sense", "(sense s ($x) external ($y) (== $x $y))"},
      {"sense s() true end sense", "(sense s () external () true)"},
      {"@include \"domain.y\";", "(include \"domain.y\")"},
  });
}

TEST_CASE("lower: external is recorded even when empty") {
  const Lowered with = lower_and_check("action a() external () signal: \"s\"; end action");
  CHECK(only<ast::ActionDecl>(with.file).has_external);
  CHECK(only<ast::ActionDecl>(with.file).is_setting());
  CHECK(only<ast::ActionDecl>(with.file).externals.empty());
  const Lowered without = lower_and_check("action a() signal: \"s\"; end action");
  CHECK_FALSE(only<ast::ActionDecl>(without.file).has_external);
}

TEST_CASE("lower: declaration names, parameters and ranges") {
  const Lowered l = lower_and_check(
      "action greet($who, $how) external ($ok) effect: greeted += <$who>; end action");
  const auto& a = only<ast::ActionDecl>(l.file);
  CHECK(l.slice(a.range) == l.tree.text());
  CHECK(l.slice(a.name.range) == "greet");
  REQUIRE(a.parameters.size() == 2);
  CHECK(a.parameters[0].name == "who");
  CHECK(l.slice(a.parameters[0].range) == "$who");
  CHECK(l.slice(a.parameters[1].range) == "$how");
  REQUIRE(a.externals.size() == 1);
  CHECK(l.slice(a.externals[0].range) == "$ok");
  REQUIRE(a.effect);
  CHECK(l.slice(a.effect->range) == "greeted += <$who>;");
  const auto& assign = a.effect->statements.at(0);
  const ast::Atom& who = assign.set_value->tuples.at(0).elements.at(0);
  CHECK(who.kind == ast::Atom::Kind::kVariable);
  CHECK(who.text == "who");
  CHECK(l.slice(who.range) == "$who");
  // The parameter and its use are different occurrences, with different ids.
  CHECK(who.id != a.parameters[0].id);
  CHECK(a.name.id != a.id);
}

TEST_CASE("lower: items keep written order across kinds") {
  CHECK(dump("fluent f; f; proc p() f; end proc f += <>; @include \"x\";") ==
        "(fluent f) (query f) (proc p () (block (query f))) (assign f += (tuple-set <>)) "
        "(include \"x\")");
  CHECK(dump("").empty());
  CHECK(dump("// only a comment\n/* and another */").empty());
}

// ====================================================================== doc comments

TEST_CASE("lower: doc comments") {
  struct Case {
    const char* source;
    const char* doc;  // of the last item
  };
  const Case cases[] = {
      {"// Where the robot is.\nfluent at[String];", "Where the robot is."},
      {"// line one\n// line two\nfluent f;", "line one\nline two"},
      {"//no space\n//  two spaces\nfluent f;", "no space\n two spaces"},
      {"// a\n//\n// b\nfluent f;", "a\n\nb"},
      {"  // indented\n  fluent f;", "indented"},
      {"// crlf\r\nfluent f;\r\n", "crlf"},
      {"// blank line after\n\nfluent f;", ""},
      {"// one\n\n// two\nfluent f;", "two"},
      {"fluent a; // about a\nfluent b;", ""},
      {"fluent a; // about a\n// about b\nfluent b;", "about b"},
      {"/* block */\nfluent f;", ""},
      {"// a\n/* block */\nfluent f;", ""},
      {"/* x */ // after a block comment\nfluent f;", ""},
      {"// doc\nfluent a; fluent b;", ""},
      {"fluent f;", ""},
      {"// not for a statement\nf;\nfluent g;", ""},
      {"// fact doc\nfact f;", "fact doc"},
      {"// action doc\naction a() end action", "action doc"},
      {"// proc doc\nproc p() f; end proc", "proc doc"},
      {"// event doc\nexogenous-event e() f; end exogenous-event", "event doc"},
      {"fluent s[{\"// no\"}];\nfluent f;", ""},
      // The comment lands inside the unclosed proc p (before its missing_closer).
      {"proc p() f;\n// doc of q\nproc q() g; end proc", "doc of q"},
  };
  for (const auto& c : cases) {
    CAPTURE(c.source);
    const Lowered l = lower_and_check(c.source);
    REQUIRE_FALSE(l.file.items.empty());
    const std::string doc = std::visit(
        [](const auto& node) -> std::string {
          if constexpr (requires { node.doc; }) {
            return node.doc;
          } else {
            return "(none)";
          }
        },
        l.file.items.back().node);
    CHECK(doc == c.doc);
  }
}

TEST_CASE("lower: doc comments attach to each declaration separately") {
  const Lowered l = lower_and_check(
      "// first\nfluent a;\n// second\n// more\naction b() end action\n\nproc c() a; end proc");
  REQUIRE(l.file.items.size() == 3);
  CHECK(std::get<ast::RelationDecl>(l.file.items[0].node).doc == "first");
  CHECK(std::get<ast::ActionDecl>(l.file.items[1].node).doc == "second\nmore");
  CHECK(std::get<ast::ProcDecl>(l.file.items[2].node).doc.empty());
}

// ====================================================================== ids

TEST_CASE("lower: ids are fresh, unique and shared by nothing") {
  const Lowered l = lower_and_check(
      "fluent F[String];\n"
      "action a($x) precondition: <$x> in F; effect: F += <$x>; signal: $x + \"!\"; end action\n"
      "proc p($x) a($x); if $x == \"a\" then F = {$x}; end if end proc\n"
      "p(\"a\");");
  // Checker verified uniqueness and density; check that they span the whole tree.
  CHECK(l.node_count > 30);
  // Ids continue across files lowered with the same allocator.
  syntax::NodeIdAllocator ids;
  DiagnosticList diagnostics;
  const auto tree = syntax::SyntaxTree::parse("fluent f;");
  const ast::File first = syntax::lower(tree, 0, ids, diagnostics);
  const ast::NodeId after_first = ids.count();
  const ast::File second = syntax::lower(tree, 1, ids, diagnostics);
  const auto& r1 = std::get<ast::RelationDecl>(first.items.at(0).node);
  const auto& r2 = std::get<ast::RelationDecl>(second.items.at(0).node);
  CHECK(r1.id == 1);
  CHECK(r2.id == after_first + 1);
  CHECK(r2.range.file == 1);
  CHECK(second.id == 1);
}

// ====================================================================== robustness

TEST_CASE("lower: erroneous trees lower what they can") {
  // A missing `end while` closes at `end proc`: both procedures survive.
  Lowered l = lower_and_check(
      "fluent f[String];\nproc p()\n  while f == {} do\n    f += {\"a\"};\nend proc\n"
      "proc q()\n  f;\nend proc\n");
  CHECK(Dumper::file(l.file) ==
        "(fluent f [String]) (proc p () (block (while (== f {}) (block (assign f += "
        "{(bare \"a\")}))))) (proc q () (block (query f)))");
  // ERROR nodes at top level and inside blocks are skipped; their neighbours stay.
  l = lower_and_check("f;\n) ) );\ng;\nproc p() a; ] ] b; end proc\n");
  CHECK(l.tree.has_errors());
  const std::string text = Dumper::file(l.file);
  CHECK(text.find("(query f)") != std::string::npos);
  CHECK(text.find("(query g)") != std::string::npos);
  CHECK(text.find("(proc p") != std::string::npos);
  // Missing pieces lower to null or empty parts, never to a crash.
  for (const char* source :
       {"test ;", "if then end if", "while do F; end while", "action a( signal: ; end action",
        "F = ;", "$x = ;", "foreach in do end for", "pick from such end pick",
        "choose or end choose", "test F == ;", "test == G;", "fluent [{", "@include ;",
        "test exists in such ;", "action a() external precondition: true; end action"}) {
    CAPTURE(source);
    lower_and_check(source);
  }
}

TEST_CASE("lower: the `external` keyword alone marks a setting action") {
  const Lowered l = lower_and_check("action a() external signal: \"s\"; end action");
  REQUIRE_FALSE(l.file.items.empty());
  for (const auto& item : l.file.items) {
    if (const auto* a = std::get_if<ast::ActionDecl>(&item.node)) CHECK(a->has_external);
  }
}

TEST_CASE("lower: deep nesting neither recurses without bound nor crashes") {
  // Parentheses are unwrapped in a loop: no depth limit applies.
  const Lowered parens =
      lower_and_check("test " + std::string(5000, '(') + "true" + std::string(5000, ')') + ";");
  CHECK(parens.diagnostics.empty());
  CHECK(only<ast::Statement>(parens.file).condition->parentheses == 5000);
  // A long concatenation is flattened without recursion.
  std::string cat = "$x = \"a\"";
  for (int i = 0; i < 5000; ++i) cat += " + $y";
  const Lowered concat = lower_and_check(cat + ";");
  CHECK(concat.diagnostics.empty());
  CHECK(only<ast::Statement>(concat.file).value->parts.size() == 5001);
  // Genuine nesting beyond the limit is cut off with one diagnostic.
  std::string nots = "test ";
  for (int i = 0; i < 3000; ++i) nots += "not ";
  // (Then pointers inside the cut are null although the tree has no syntax error.)
  const Lowered deep = lower_leniently(nots + "true;");
  REQUIRE(deep.diagnostics.size() == 1);
  CHECK(deep.diagnostics.all()[0].code == "E001");
  std::string ifs;
  for (int i = 0; i < 1500; ++i) ifs += "if true then ";
  ifs += "f;";
  for (int i = 0; i < 1500; ++i) ifs += " end if";
  const Lowered nested = lower_leniently(ifs);
  CHECK(nested.diagnostics.size() == 1);
  // Nesting below the limit is untouched.
  std::string ok = "test ";
  for (int i = 0; i < 500; ++i) ok += "not ";
  CHECK(lower_and_check(ok + "true;").diagnostics.empty());
}

TEST_CASE("lower: every corpus input lowers without crashing") {
  const auto files =
      files_under(fs::path(YAGI_SOURCE_DIR) / "tree-sitter-yagi" / "test" / "corpus", {".txt"});
  REQUIRE_FALSE(files.empty());
  size_t count = 0;
  for (const auto& file : files) {
    for (const auto& input : corpus_inputs(file)) {
      CAPTURE(file.filename().string());
      CAPTURE(input);
      lower_and_check(input);
      ++count;
    }
  }
  CHECK(count >= 10);
}

TEST_CASE("lower: every sample lowers completely, without diagnostics") {
  const auto files = files_under(fs::path(YAGI_SOURCE_DIR) / "samples", {".y", ".yagi"});
  REQUIRE(files.size() >= 6);
  for (const auto& file : files) {
    CAPTURE(file.string());
    const Lowered l = lower_and_check(slurp(file));
    CHECK_FALSE(l.tree.has_errors());
    CHECK(l.diagnostics.empty());
    CHECK_FALSE(l.file.items.empty());
  }
}

TEST_CASE("lower: random bytes, token soup, truncations and mutations never crash") {
  std::mt19937 random(20240611);  // fixed: failures must be reproducible
  // YAGI_FUZZ_SCALE=N runs N times as many cases (for a longer local soak).
  const char* scale_env = std::getenv("YAGI_FUZZ_SCALE");
  const int scale = scale_env != nullptr ? std::max(1, std::atoi(scale_env)) : 1;
  const auto pick = [&](size_t n) {
    return std::uniform_int_distribution<size_t>(0, n == 0 ? 0 : n - 1)(random);
  };
  for (int i = 0; i < 300 * scale; ++i) {
    std::string bytes(pick(200), '\0');
    for (char& c : bytes) c = static_cast<char>(pick(256));
    lower_and_check(bytes);
  }
  const std::vector<std::string> tokens = {"fluent",
                                           "fact",
                                           "action",
                                           "proc",
                                           "exogenous-event",
                                           "sense",
                                           "end",
                                           "if",
                                           "then",
                                           "else",
                                           "while",
                                           "do",
                                           "foreach",
                                           "for",
                                           "in",
                                           "pick",
                                           "from",
                                           "such",
                                           "choose",
                                           "or",
                                           "search",
                                           "test",
                                           "not",
                                           "exists",
                                           "all",
                                           "implies",
                                           "and",
                                           "true",
                                           "false",
                                           "external",
                                           "precondition",
                                           "effect",
                                           "signal",
                                           ":",
                                           "String",
                                           "@include",
                                           "f",
                                           "g",
                                           "$x",
                                           "$y",
                                           "\"a\"",
                                           "\"M1\"",
                                           "\"M9\"",
                                           "\"",
                                           "...",
                                           "{",
                                           "}",
                                           "[",
                                           "]",
                                           "<",
                                           ">",
                                           "(",
                                           ")",
                                           ",",
                                           ";",
                                           "=",
                                           "+=",
                                           "-=",
                                           "==",
                                           "!=",
                                           "<=",
                                           ">=",
                                           "+",
                                           "-",
                                           "_",
                                           "*",
                                           "// c\n",
                                           "/* c */",
                                           "/*",
                                           "\n",
                                           " "};
  for (int i = 0; i < 1500 * scale; ++i) {
    std::string soup;
    for (size_t n = pick(60); n > 0; --n) soup += tokens[pick(tokens.size())] + " ";
    lower_and_check(soup);
  }
  for (const auto& file : files_under(fs::path(YAGI_SOURCE_DIR) / "samples", {".y", ".yagi"})) {
    const std::string text = slurp(file);
    CAPTURE(file.string());
    for (int i = 0; i < 60 * scale; ++i) {
      lower_and_check(text.substr(0, pick(text.size() + 1)));
      std::string mutated = text;
      for (int edits = 0; edits < 3; ++edits) {
        const size_t at = pick(mutated.size() + 1);
        if (pick(2) == 0 && at < mutated.size()) {
          mutated.erase(at, 1 + pick(8));
        } else {
          mutated.insert(at, tokens[pick(tokens.size())]);
        }
      }
      lower_and_check(mutated);
    }
  }
}
