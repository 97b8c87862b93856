// The concrete-tree helpers of the lowering: node kinds, field lookup, ranges and text, the
// nesting guard.

#include <algorithm>
#include <array>
#include <string>
#include <utility>

#include "lower_context.hpp"
#include "yagi/diagnostics/codes.hpp"

namespace yagi::syntax::lowering {

namespace {

using KindEntry = std::pair<std::string_view, NodeKind>;

// Sorted by name for binary search.
constexpr auto kKinds = std::to_array<KindEntry>({
    {"action_declaration", NodeKind::kActionDeclaration},
    {"boolean", NodeKind::kBoolean},
    {"call_statement", NodeKind::kCallStatement},
    {"choose_statement", NodeKind::kChooseStatement},
    {"comment", NodeKind::kComment},
    {"comparison", NodeKind::kComparison},
    {"concatenation", NodeKind::kConcatenation},
    {"conjunction", NodeKind::kConjunction},
    {"disjunction", NodeKind::kDisjunction},
    {"domain", NodeKind::kDomain},
    {"ellipsis", NodeKind::kEllipsis},
    {"empty_statement", NodeKind::kEmptyStatement},
    {"exogenous_event_declaration", NodeKind::kExogenousEventDeclaration},
    {"fact_declaration", NodeKind::kFactDeclaration},
    {"finite_domain", NodeKind::kFiniteDomain},
    {"fluent_assignment", NodeKind::kFluentAssignment},
    {"fluent_declaration", NodeKind::kFluentDeclaration},
    {"fluent_query", NodeKind::kFluentQuery},
    {"foreach_statement", NodeKind::kForeachStatement},
    {"identifier", NodeKind::kIdentifier},
    {"if_statement", NodeKind::kIfStatement},
    {"implication", NodeKind::kImplication},
    {"include_directive", NodeKind::kIncludeDirective},
    {"membership", NodeKind::kMembership},
    {"negation", NodeKind::kNegation},
    {"parenthesized_formula", NodeKind::kParenthesizedFormula},
    {"pick_statement", NodeKind::kPickStatement},
    {"procedure_declaration", NodeKind::kProcedureDeclaration},
    {"quantified_formula", NodeKind::kQuantifiedFormula},
    {"relation_reference", NodeKind::kRelationReference},
    {"search_statement", NodeKind::kSearchStatement},
    {"sense_declaration", NodeKind::kSenseDeclaration},
    {"set_literal", NodeKind::kSetLiteral},
    {"set_operation", NodeKind::kSetOperation},
    {"string", NodeKind::kString},
    {"string_domain", NodeKind::kStringDomain},
    {"test_statement", NodeKind::kTestStatement},
    {"tuple", NodeKind::kTuple},
    {"unknown", NodeKind::kUnknown},
    {"variable", NodeKind::kVariable},
    {"variable_assignment", NodeKind::kVariableAssignment},
    {"while_statement", NodeKind::kWhileStatement},
    {"wildcard", NodeKind::kWildcard},
});

static_assert(std::is_sorted(kKinds.begin(), kKinds.end(),
                             [](const KindEntry& a, const KindEntry& b) {
                               return a.first < b.first;
                             }));

}  // namespace

NodeKind kind_of(TSNode node) {
  // Anonymous tokens share names with nothing we dispatch on, but `String` or `true` must
  // never be mistaken for a node kind, so only named nodes are looked up.
  if (ts_node_is_null(node) || !ts_node_is_named(node) || is_error(node)) {
    return NodeKind::kOther;
  }
  const std::string_view type = ts_node_type(node);
  const auto* it =
      std::lower_bound(kKinds.begin(), kKinds.end(), type,
                       [](const KindEntry& e, std::string_view t) { return e.first < t; });
  return it != kKinds.end() && it->first == type ? it->second : NodeKind::kOther;
}

bool is_set_kind(NodeKind kind) {
  return kind == NodeKind::kRelationReference || kind == NodeKind::kSetLiteral ||
         kind == NodeKind::kTuple || kind == NodeKind::kSetOperation;
}

bool is_value_kind(NodeKind kind) {
  return kind == NodeKind::kString || kind == NodeKind::kVariable ||
         kind == NodeKind::kConcatenation;
}

TSNode field(TSNode node, std::string_view name) {
  // The runtime's own lookup walks the children without allocating a cursor; lowering calls
  // this for nearly every node, so it dominates lowering time otherwise.
  if (ts_node_is_null(node)) return TSNode{};
  const TSNode child =
      ts_node_child_by_field_name(node, name.data(), static_cast<uint32_t>(name.size()));
  if (ts_node_is_null(child) || is_error(child) || ts_node_is_extra(child)) return TSNode{};
  return child;
}

TSNode first_token(TSNode node) {
  TSNode found{};
  if (ts_node_is_null(node)) {
    return found;
  }
  const uint32_t count = ts_node_child_count(node);
  for (uint32_t i = 0; i < count; ++i) {
    const TSNode child = ts_node_child(node, i);
    if (!ts_node_is_extra(child)) {
      return child;
    }
  }
  return found;
}

bool has_token(TSNode node, std::string_view type) {
  // Looks one level into ERROR children too: there the recovery often parks the token whose
  // construct it could not finish (`external` without its list).
  const uint32_t count = ts_node_is_null(node) ? 0 : ts_node_child_count(node);
  for (uint32_t i = 0; i < count; ++i) {
    const TSNode child = ts_node_child(node, i);
    if (!ts_node_is_named(child) && type == ts_node_type(child)) {
      return true;
    }
    if (is_error(child)) {
      const uint32_t inner = ts_node_child_count(child);
      for (uint32_t j = 0; j < inner; ++j) {
        const TSNode token = ts_node_child(child, j);
        if (!ts_node_is_named(token) && type == ts_node_type(token)) {
          return true;
        }
      }
    }
  }
  return false;
}

std::string_view Context::text(TSNode node) const {
  return ts_node_is_null(node) ? std::string_view() : tree_.text_of(node);
}

SourceRange Context::range(TSNode node) const {
  if (ts_node_is_null(node)) {
    return range(0, 0);
  }
  // Clamp to the text, so every range can be sliced even if a tree and its text disagree.
  const auto size = static_cast<uint32_t>(tree_.text().size());
  const uint32_t end = std::min(ts_node_end_byte(node), size);
  const uint32_t begin = std::min(ts_node_start_byte(node), end);
  return range(begin, end);
}

SourceRange Context::missing_in(TSNode parent) const {
  const SourceRange whole = range(parent);
  return range(whole.bytes.end, whole.bytes.end);
}

bool Context::enter(TSNode node) {
  if (depth_ >= kMaxDepth) {
    if (!reported_depth_) {
      reported_depth_ = true;
      report(diagnostics_, Code::kSyntaxError, range(node),
             "nested too deeply: more than " + std::to_string(kMaxDepth) +
                 " levels of formulas, sets or statements; the inner part is not analysed");
    }
    return false;
  }
  ++depth_;
  return true;
}

std::string string_value(std::string_view token) {
  if (token.empty() || token.front() != '"') {
    return std::string(token);  // a MISSING string is empty; nothing else lacks the quote
  }
  token.remove_prefix(1);
  // An unterminated string ends at its line's end without a closing quote (grammar.js).
  if (!token.empty() && token.back() == '"') {
    token.remove_suffix(1);
  }
  return std::string(token);
}

std::string variable_name(std::string_view token) {
  if (!token.empty() && token.front() == '$') {
    token.remove_prefix(1);
  }
  return std::string(token);
}

}  // namespace yagi::syntax::lowering
