#include "yagi/syntax/call_context.hpp"

#include <cctype>
#include <string_view>
#include <vector>

namespace yagi::syntax {
namespace {

void collect_tokens(TSTreeCursor& cursor, uint32_t offset, std::vector<TSNode>& out) {
  const TSNode node = ts_tree_cursor_current_node(&cursor);
  if (ts_node_start_byte(node) >= offset) return;
  if (ts_node_child_count(node) == 0) {
    if (ts_node_end_byte(node) > ts_node_start_byte(node) &&
        std::string_view(ts_node_type(node)) != "comment") {
      out.push_back(node);
    }
    return;
  }
  if (!ts_tree_cursor_goto_first_child(&cursor)) return;
  do {
    if (ts_node_start_byte(ts_tree_cursor_current_node(&cursor)) >= offset) break;
    collect_tokens(cursor, offset, out);
  } while (ts_tree_cursor_goto_next_sibling(&cursor));
  ts_tree_cursor_goto_parent(&cursor);
}

/// The tokens (leaves) that start before `offset`, in document order, without comments and
/// without zero-width (MISSING) tokens. A cursor, since ts_node_child is linear in the index
/// on this runtime.
std::vector<TSNode> tokens_before(TSNode root, uint32_t offset) {
  std::vector<TSNode> out;
  TSTreeCursor cursor = ts_tree_cursor_new(root);
  collect_tokens(cursor, offset, out);
  ts_tree_cursor_delete(&cursor);
  return out;
}

bool is_keyword(std::string_view type, bool named) {
  return !named && !type.empty() &&
         (std::isalpha(static_cast<unsigned char>(type.front())) != 0 || type.front() == '@');
}

bool is_declaration_keyword(std::string_view type) {
  return type == "action" || type == "proc" || type == "exogenous-event" || type == "sense";
}

/// Tokens that may stand in an argument list being typed: values, `+`, `,`, and names and
/// wildcards that error recovery leaves there.
bool may_stand_in_arguments(std::string_view type) {
  return type == "string" || type == "variable" || type == "identifier" || type == "+" ||
         type == "," || type == "wildcard" || type == "unknown" || type == "_" || type == "*";
}

/// An identifier, or what error recovery made of one where no call may stand (a nested
/// call, invalid but typed): a named token or ERROR spelled like an identifier.
bool is_callee(const SyntaxTree& tree, TSNode token) {
  const std::string_view type = ts_node_type(token);
  if (type == "identifier") return true;
  if (!ts_node_is_named(token) && type != "ERROR") return false;
  const std::string_view text = tree.text_of(token);
  if (text.empty() || std::isalpha(static_cast<unsigned char>(text.front())) == 0) return false;
  for (const char c : text) {
    if (std::isalnum(static_cast<unsigned char>(c)) == 0 && c != '_') return false;
  }
  return true;
}

}  // namespace

std::optional<CallContext> call_at(const SyntaxTree& tree, uint32_t offset) {
  const std::vector<TSNode> tokens = tokens_before(tree.root(), offset);
  int depth = 0;      // closers seen and not yet matched, walking backwards
  size_t commas = 0;  // commas at depth 0 since the innermost open bracket
  for (size_t i = tokens.size(); i-- > 0;) {
    const TSNode token = tokens[i];
    const std::string_view type = ts_node_type(token);
    if (type == ";") return std::nullopt;
    if (type == ")" || type == ">" || type == "}") {
      ++depth;
      continue;
    }
    if (type == "(" || type == "<" || type == "{") {
      if (depth > 0) {
        --depth;
        continue;
      }
      if (type == "(" && i > 0 && is_callee(tree, tokens[i - 1])) {
        const TSNode parent = ts_node_parent(token);
        if (!ts_node_is_null(parent) &&
            std::string_view(ts_node_type(parent)) == "parameter_list") {
          return std::nullopt;
        }
        // `action name(` declares (but `end action` closes, and a call may follow it).
        if (i > 1 && is_declaration_keyword(ts_node_type(tokens[i - 2])) &&
            !(i > 2 && std::string_view(ts_node_type(tokens[i - 3])) == "end")) {
          return std::nullopt;
        }
        const TSNode name = tokens[i - 1];
        return CallContext{std::string(tree.text_of(name)),
                           {ts_node_start_byte(name), ts_node_end_byte(name)},
                           {ts_node_start_byte(token), ts_node_end_byte(token)},
                           commas};
      }
      // A tuple, set or group nested in the arguments: it is one argument of the call
      // around it, so the commas inside it do not count there.
      commas = 0;
      continue;
    }
    if (depth > 0) continue;
    if (type == ",") {
      ++commas;
      continue;
    }
    if (is_keyword(type, ts_node_is_named(token)) || !may_stand_in_arguments(type)) {
      return std::nullopt;
    }
  }
  return std::nullopt;
}

}  // namespace yagi::syntax
