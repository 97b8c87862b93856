#pragma once

// Internal to the semantic analysis: the state shared by its passes.
//
//   declarations.cpp  pass 1: symbol tables, redeclarations, declaration-level checks
//   resolver.cpp      pass 2: every occurrence resolved, statement and formula checks
//   search_check.cpp  setting actions reachable from `search`, with the call chain
//   domain_check.cpp  arity of tuples and statically provable domain violations

#include <string>
#include <unordered_map>
#include <vector>

#include "yagi/diagnostics/codes.hpp"
#include "yagi/sema/model.hpp"

namespace yagi::sema {

/// Where a top-level item stands in execution order, for "declared before use" (spec 2).
using ItemIndex = size_t;

struct Analysis {
  const frontend::Program& program;
  DiagnosticList& out;
  SemanticModel model;

  /// Execution-order index of each top-level declaration, by declaring node id.
  std::unordered_map<ast::NodeId, ItemIndex> declared_at;
  /// Symbol of each declaration, by declaring node id.
  std::unordered_map<ast::NodeId, SymbolId> declaration_symbol;
  /// First top-level assignment of each global variable.
  struct Global {
    SymbolId symbol;
    ItemIndex item;
  };
  std::unordered_map<std::string, Global> globals;

  Analysis(const frontend::Program& p, DiagnosticList& d) : program(p), out(d) {}

  Diagnostic& report(Code code, SourceRange range, std::string message) {
    return yagi::report(out, code, range, std::move(message));
  }
  /// "12:3": the 1-based line and column of a range's start.
  std::string where(const SourceRange& range) const;
};

void collect_declarations(Analysis& analysis);
void resolve_program(Analysis& analysis);
void check_search_blocks(Analysis& analysis);

/// The arity of a set expression if it is known statically (`{}` has any arity: nullopt).
std::optional<size_t> set_arity(const Analysis& analysis, const ast::SetExpr& set);

/// "a" or "an", for the noun that follows.
std::string article(std::string_view noun);

/// "`while`", "`action goto`": how messages quote source text.
std::string quoted(std::string_view text);

}  // namespace yagi::sema
