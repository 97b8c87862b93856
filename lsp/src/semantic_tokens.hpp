#pragma once

// textDocument/semanticTokens/{full, full/delta, range}: every occurrence of the document
// that the core's semantic model resolved (by node id), classified by what it refers to:
// fluents and facts, actions, setting actions and procedures, events, parameters and
// variables, and whether it is the declaration.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "analysis.hpp"
#include "convert.hpp"

namespace yagi::lsp {

/// The legend's token types, in the contract's order (the index is the LSP type number).
enum class TokenType : uint32_t {
  kFluent,
  kFact,
  kAction,
  kSettingAction,
  kProcedure,
  kEvent,
  kParameter,
  kVariable,
};

/// Modifier bits, in the legend's order.
inline constexpr uint32_t kModDeclaration = 1u << 0;
inline constexpr uint32_t kModReadonly = 1u << 1;

/// {tokenTypes, tokenModifiers} for the capability.
json semantic_tokens_legend();
/// The semanticTokensProvider capability: the legend, full with delta, range.
json semantic_tokens_options();

struct SemanticToken {
  uint32_t line = 0;
  uint32_t column = 0;  // in the negotiated encoding's units
  uint32_t length = 0;  // likewise
  TokenType type = TokenType::kVariable;
  uint32_t modifiers = 0;
  friend bool operator==(const SemanticToken&, const SemanticToken&) = default;
};

/// The document's tokens overlapping `range` (every token when absent), sorted by position,
/// none overlapping another, none spanning a line break (such a token is cut at each line).
std::vector<SemanticToken> semantic_tokens(const Analysis& analysis, Encoding encoding,
                                           std::optional<ByteRange> range = std::nullopt);

/// LSP's relative encoding: five integers per token (delta line, delta start relative to the
/// previous token on the same line, length, type, modifiers).
std::vector<uint32_t> encode_tokens(const std::vector<SemanticToken>& tokens);

struct TokenEdit {
  uint32_t start = 0;          // index into the previous integer array
  uint32_t delete_count = 0;   // integers removed there
  std::vector<uint32_t> data;  // integers inserted there
};

/// The edits that turn `before` into `after`: none when they are equal, else one edit that
/// replaces what lies between their common prefix and common suffix.
std::vector<TokenEdit> token_edits(const std::vector<uint32_t>& before,
                                   const std::vector<uint32_t>& after);

/// Remembers the last full or delta result per document, so that a delta request can answer
/// edits against it.
class SemanticTokensCache {
 public:
  /// {resultId, data}.
  json full(const std::string& uri, const Analysis& analysis, Encoding encoding);
  /// {resultId, edits} against `previous_result_id` when it is the document's last result,
  /// else a full result.
  json delta(const std::string& uri, const std::string& previous_result_id,
             const Analysis& analysis, Encoding encoding);
  /// {data} for the tokens overlapping `range` (not remembered).
  static json range(const Analysis& analysis, ByteRange range, Encoding encoding);
  /// Drops the document's last result (it was closed).
  void forget(const std::string& uri) { last_.erase(uri); }

 private:
  struct Last {
    std::string id;
    std::vector<uint32_t> data;
  };
  std::string remember(const std::string& uri, std::vector<uint32_t> data);

  std::map<std::string, Last> last_;  // by URI
  uint64_t next_id_ = 1;
};

}  // namespace yagi::lsp
