#pragma once

// The typed abstract syntax tree of YAGI (spec sections 2-7), lowered from the concrete
// tree. No tree-sitter type appears here. Every node carries the source range of what the
// user wrote, and a NodeId that is unique within a Program, so that analyses (name
// resolution, the linter, the language server) can attach facts to nodes by id.
//
// Lowering desugars the paper shorthand into canonical forms and records that it did
// (`Tuple::bare_value`, `SetExpr::from_tuple`, `DomainValue::from_range`), so tools can still
// point at, and the formatter can still print, what the user wrote.
//
// Nodes are "fat" structs with a kind tag rather than class hierarchies: the language is
// small, and a switch over a kind is the clearest way to walk it.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "yagi/source/source.hpp"

namespace yagi::ast {

using NodeId = uint32_t;
inline constexpr NodeId kNoNode = 0;

struct Node {
  NodeId id = kNoNode;
  SourceRange range;
};

/// An identifier occurrence: a relation, callable or event name.
struct Name : Node {
  std::string text;
};

/// A variable occurrence `$x`; `name` excludes the `$`.
struct Variable : Node {
  std::string name;
};

// ------------------------------------------------------------------ values and tuples (7)

/// A string literal or a variable: the operands of concatenation and the tuple elements.
struct Atom : Node {
  enum class Kind { kString, kVariable, kWildcard, kUnknown };
  Kind kind = Kind::kString;
  std::string text;  // kString: the value (without quotes); kVariable: the name (without `$`)
};

/// `value {+ value}`: string concatenation, flattened. Never empty; parts are kString or
/// kVariable atoms.
struct ValueExpr : Node {
  std::vector<Atom> parts;
};

struct Tuple : Node {
  std::vector<Atom> elements;
  /// A bare value in a set literal (`{"P"}`), desugared to the 1-tuple `<"P">`.
  bool bare_value = false;
};

// ------------------------------------------------------------------ sets (7)

struct SetExpr : Node {
  enum class Kind { kRelation, kLiteral, kUnion, kDifference };
  Kind kind = Kind::kLiteral;
  Name relation;                   // kRelation
  std::vector<Tuple> tuples;       // kLiteral
  bool from_tuple = false;         // kLiteral written as a bare tuple: `F += <"a">;`
  std::unique_ptr<SetExpr> left;   // kUnion, kDifference
  std::unique_ptr<SetExpr> right;  // kUnion, kDifference
};

// ------------------------------------------------------------------ formulas (6)

/// A comparison operand: a value expression or a set expression (exactly one is set).
struct Operand {
  std::unique_ptr<ValueExpr> value;
  std::unique_ptr<SetExpr> set;
  bool is_set() const { return set != nullptr; }
  const SourceRange& range() const { return set ? set->range : value->range; }
};

enum class CompareOp { kEq, kNe, kLt, kLe, kGt, kGe };

struct Formula : Node {
  enum class Kind {
    kTrue,
    kFalse,
    kMembership,  // pattern in source
    kCompare,     // lhs op rhs
    kNot,         // not left
    kAnd,         // left and right
    kOr,          // left or right
    kImplies,     // left implies right
    kExists,      // exists pattern in source [such left]
    kAll,         // all pattern in source [such left]
  };
  Kind kind = Kind::kTrue;
  Tuple pattern;                    // kMembership, kExists, kAll
  std::unique_ptr<SetExpr> source;  // kMembership, kExists, kAll
  CompareOp op = CompareOp::kEq;    // kCompare
  Operand lhs, rhs;                 // kCompare
  std::unique_ptr<Formula> left;    // kNot, kAnd, kOr, kImplies; kExists/kAll: `such` (or null)
  std::unique_ptr<Formula> right;   // kAnd, kOr, kImplies
  /// How many pairs of parentheses the user wrote around this formula (kept, never changed).
  uint32_t parentheses = 0;
};

// ------------------------------------------------------------------ statements (5)

struct Statement;

struct Block : Node {
  std::vector<Statement> statements;
};

enum class AssignOp { kAssign, kAdd, kRemove };

struct Statement : Node {
  enum class Kind {
    kCall,            // name(arguments);
    kFluentAssign,    // name op set_value;
    kVariableAssign,  // variable = value;
    kQuery,           // name;
    kTest,            // test condition;
    kIf,              // if condition then body [else else_body] end if
    kWhile,           // while condition do body end while
    kForeach,         // foreach pattern in source do body end for
    kPick,            // pick pattern from source such body end pick
    kChoose,          // choose branches[0] or branches[1] ... end choose
    kSearch,          // search body end search
    kEmpty,           // ;
  };
  Kind kind = Kind::kEmpty;
  Name name;                               // kCall, kFluentAssign, kQuery
  std::vector<ValueExpr> arguments;        // kCall
  AssignOp assign_op = AssignOp::kAssign;  // kFluentAssign
  std::unique_ptr<SetExpr> set_value;      // kFluentAssign
  Variable variable;                       // kVariableAssign
  std::unique_ptr<ValueExpr> value;        // kVariableAssign
  std::unique_ptr<Formula> condition;      // kTest, kIf, kWhile
  Tuple pattern;                           // kForeach, kPick
  std::unique_ptr<SetExpr> source;         // kForeach, kPick
  Block body;                              // kIf (then), kWhile, kForeach, kPick, kSearch
  std::optional<Block> else_body;          // kIf
  std::vector<Block> branches;             // kChoose
  /// The range of the statement's leading keyword (`while`, `if`, ...), for messages such as
  /// "`while` at 3:5 is not closed".
  SourceRange keyword;
};

// ------------------------------------------------------------------ declarations (3, 4)

struct DomainValue {
  std::string text;
  SourceRange range;        // the string literal, or for generated values the whole range
  bool from_range = false;  // generated by a `...` range
};

struct Domain : Node {
  bool is_string = false;           // `String`: any value
  std::vector<DomainValue> values;  // finite domains, ranges expanded, in written order
};

struct RelationDecl : Node {
  bool is_fact = false;
  Name name;
  std::vector<Domain> columns;
  std::string doc;  // the doc comment (spec 1), without the `//` markers
};

struct ActionDecl : Node {
  Name name;
  std::vector<Variable> parameters;
  bool has_external = false;  // `external (...)` written (a setting action)
  std::vector<Variable> externals;
  std::unique_ptr<Formula> precondition;
  std::optional<Block> effect;
  std::unique_ptr<ValueExpr> signal;
  std::string doc;
  bool is_setting() const { return has_external; }
};

struct ProcDecl : Node {
  Name name;
  std::vector<Variable> parameters;
  Block body;
  std::string doc;
};

struct EventDecl : Node {
  Name name;
  std::vector<Variable> parameters;
  Block body;
  std::string doc;
};

struct SenseDecl : Node {
  Name name;
  std::vector<Variable> parameters;
  std::vector<Variable> externals;
  std::unique_ptr<Formula> condition;
};

struct IncludeDirective : Node {
  std::string path;           // as written
  FileId resolved = kNoFile;  // filled by the program loader; kNoFile if it failed
};

/// A top-level item, in written order.
struct Item {
  std::variant<RelationDecl, ActionDecl, ProcDecl, EventDecl, SenseDecl, Statement,
               IncludeDirective>
      node;
};

/// The items of one source file, lowered.
struct File {
  FileId id = kNoFile;
  std::vector<Item> items;
};

}  // namespace yagi::ast
