#pragma once

// Every diagnostic code of the core (`yagi check`), with its stable kebab-case name, default
// severity and one-line summary. docs/diagnostics.md has one entry per code with a bad and a
// good example; tests/fixtures/check has at least one fixture per code.

#include <span>
#include <string_view>

#include "yagi/diagnostics/diagnostic.hpp"

namespace yagi {

// X(constant, "code", "name", severity, "summary")
#define YAGI_CORE_DIAGNOSTICS(X)                                                                   \
  X(kSyntaxError, "E001", "syntax-error", kError, "unexpected text")                               \
  X(kMissingToken, "E002", "missing-token", kError, "a required token is missing")                 \
  X(kUnclosedConstruct, "E003", "unclosed-construct", kError,                                      \
    "a construct is not closed by its `end` keyword")                                              \
  X(kUnterminatedString, "E004", "unterminated-string", kError, "a string has no closing quote")   \
  X(kUnterminatedComment, "E005", "unterminated-comment", kError,                                  \
    "a block comment has no closing `*/`")                                                         \
  X(kIncludeNotFound, "E010", "include-not-found", kError, "an included file cannot be read")      \
  X(kIncludeCycle, "E011", "include-cycle", kError, "files include each other in a cycle")         \
  X(kUndeclaredRelation, "E020", "undeclared-relation", kError,                                    \
    "a fluent or fact is used but never declared")                                                 \
  X(kUndeclaredCallable, "E021", "undeclared-callable", kError,                                    \
    "an action or procedure is called but never declared")                                         \
  X(kWrongArgumentCount, "E023", "wrong-argument-count", kError,                                   \
    "a call passes a different number of arguments than the callee has parameters")                \
  X(kTupleArity, "E024", "tuple-arity", kError, "a tuple's arity differs from the relation's")     \
  X(kRedeclaration, "E025", "redeclaration", kError,                                               \
    "a relation, callable or event is declared twice")                                             \
  X(kUsedBeforeDeclaration, "E026", "used-before-declaration", kError,                             \
    "a top-level statement uses a name declared only later")                                       \
  X(kReservedName, "E027", "reserved-name", kError, "a keyword is used as a name")                 \
  X(kDuplicateParameter, "E028", "duplicate-parameter", kError,                                    \
    "a parameter or external variable is listed twice")                                            \
  X(kEmptyExternalList, "E029", "empty-external-list", kError, "`external ()` lists no variable")  \
  X(kValueSetComparison, "E030", "value-set-comparison", kError, "a value is compared with a set") \
  X(kUnboundVariable, "E031", "unbound-variable", kError, "a variable is read before it is bound") \
  X(kNotAllowedInEffect, "E040", "not-allowed-in-effect", kError,                                  \
    "an effect block contains an action call, search, choose, while or test")                      \
  X(kFactAssignedInBody, "E041", "fact-assigned-in-body", kError,                                  \
    "a fact is assigned inside an action, procedure or event")                                     \
  X(kSettingActionWithoutSignal, "E042", "setting-action-without-signal", kError,                  \
    "a setting action (with `external`) has no signal")                                            \
  X(kSettingActionInSearch, "E043", "setting-action-in-search", kError,                            \
    "a setting action is reachable from a search block")                                           \
  X(kSenseUnsupported, "E050", "sense-unsupported", kError,                                        \
    "sense declarations are not supported")                                                        \
  X(kUnknownUnsupported, "E051", "unknown-value-unsupported", kError,                              \
    "the unknown value `*` is not supported")                                                      \
  X(kBadRange, "E060", "bad-range", kError, "a `...` range in a domain is malformed")              \
  X(kWildcardOverString, "E061", "wildcard-over-string-domain", kError,                            \
    "`_` in an assigned set stands for a `String` column")                                         \
  X(kDomainViolation, "E062", "domain-violation", kError,                                          \
    "a constant assigned into a relation lies outside the column's domain")                        \
  X(kPatternOutsideDomain, "W001", "pattern-outside-domain", kWarning,                             \
    "a constant in a pattern lies outside the column's domain, so it never matches")

enum class Code {
#define YAGI_CODE_ENUM(constant, code, name, severity, summary) constant,
  YAGI_CORE_DIAGNOSTICS(YAGI_CODE_ENUM)
#undef YAGI_CODE_ENUM
};

struct CodeInfo {
  Code id;
  std::string_view code;
  std::string_view name;
  Severity severity;
  std::string_view summary;
};

const CodeInfo& code_info(Code code);
std::span<const CodeInfo> all_codes();

/// Whether `code` is one of the syntax codes (E001–E005), which the parser's diagnostics use.
bool is_syntax_code(std::string_view code);

/// Adds a diagnostic with the code's stable string and default severity.
Diagnostic& report(DiagnosticList& list, Code code, SourceRange range, std::string message);

}  // namespace yagi
