#include "semantic_tokens.hpp"

#include <algorithm>

namespace yagi::lsp {
namespace {

struct Classified {
  TokenType type;
  uint32_t modifiers;
};

Classified classify(const sema::SemanticModel& model, const sema::Symbol& symbol) {
  using sema::SymbolKind;
  switch (symbol.kind) {
    case SymbolKind::kFluent:
      return {TokenType::kFluent, 0};
    case SymbolKind::kFact:
      return {TokenType::kFact, kModReadonly};
    case SymbolKind::kAction: {
      const ast::ActionDecl* decl = model.action(symbol.name);
      return {
          decl != nullptr && decl->is_setting() ? TokenType::kSettingAction : TokenType::kAction,
          0};
    }
    case SymbolKind::kProcedure:
      return {TokenType::kProcedure, 0};
    case SymbolKind::kEvent:
      return {TokenType::kEvent, 0};
    case SymbolKind::kParameter:
    case SymbolKind::kExternal:  // declared in the header like a parameter, bound by the robot
      return {TokenType::kParameter, 0};
    case SymbolKind::kLocal:
    case SymbolKind::kGlobal:
    case SymbolKind::kBinder:
      return {TokenType::kVariable, 0};
  }
  return {TokenType::kVariable, 0};
}

/// A resolved occurrence of the document: its bytes and classification.
struct Occurrence {
  ByteRange bytes;
  Classified what;
};

std::vector<Occurrence> occurrences(const Analysis& analysis) {
  std::vector<Occurrence> out;
  for (ast::NodeId id = 1; id <= analysis.program.node_count; ++id) {
    const SourceRange* range = analysis.model.occurrence_range(id);
    if (range == nullptr || range->file != analysis.file) continue;
    if (range->bytes.end <= range->bytes.begin) continue;
    const sema::Symbol* symbol = analysis.model.resolve(id);
    if (symbol == nullptr) continue;
    Classified what = classify(analysis.model, *symbol);
    if (*range == symbol->range) what.modifiers |= kModDeclaration;
    out.push_back({range->bytes, what});
  }
  std::sort(out.begin(), out.end(), [](const Occurrence& a, const Occurrence& b) {
    if (a.bytes.begin != b.bytes.begin) return a.bytes.begin < b.bytes.begin;
    return a.bytes.end > b.bytes.end;  // the longer first; the shorter is dropped below
  });
  // Desugared forms can give two nodes one range; tokens must not overlap.
  std::vector<Occurrence> kept;
  for (const Occurrence& o : out) {
    if (!kept.empty() && o.bytes.begin < kept.back().bytes.end) continue;
    kept.push_back(o);
  }
  return kept;
}

/// Appends the token for `bytes`, one piece per line it touches.
void add_token(const SourceFile& file, ByteRange bytes, Classified what, Encoding encoding,
               std::vector<SemanticToken>& out) {
  const Position start = file.position(bytes.begin, encoding);
  const Position end = file.position(bytes.end, encoding);
  for (uint32_t line = start.line; line <= end.line; ++line) {
    const uint32_t first = line == start.line ? start.column : 0;
    uint32_t last = end.column;
    if (line != end.line) {
      // The line's end, before its line break (LineIndex maps a column past it there).
      const uint32_t line_end = file.offset(Position{line, UINT32_MAX}, encoding);
      last = file.position(line_end, encoding).column;
    }
    if (last > first) out.push_back({line, first, last - first, what.type, what.modifiers});
  }
}

json to_json(const std::vector<TokenEdit>& edits) {
  json out = json::array();
  for (const TokenEdit& e : edits) {
    out.push_back({{"start", e.start}, {"deleteCount", e.delete_count}, {"data", e.data}});
  }
  return out;
}

}  // namespace

json semantic_tokens_legend() {
  return json{{"tokenTypes",
               {"fluent", "fact", "action", "settingAction", "procedure", "event", "parameter",
                "variable"}},
              {"tokenModifiers", {"declaration", "readonly"}}};
}

json semantic_tokens_options() {
  return json{{"legend", semantic_tokens_legend()}, {"full", {{"delta", true}}}, {"range", true}};
}

std::vector<SemanticToken> semantic_tokens(const Analysis& analysis, Encoding encoding,
                                           std::optional<ByteRange> range) {
  std::vector<SemanticToken> out;
  if (!analysis.program.loaded || analysis.file >= analysis.program.sources.size()) return out;
  const SourceFile& file = analysis.source();
  for (const Occurrence& o : occurrences(analysis)) {
    if (range && !(o.bytes.begin < range->end && range->begin < o.bytes.end)) continue;
    add_token(file, o.bytes, o.what, encoding, out);
  }
  return out;
}

std::vector<uint32_t> encode_tokens(const std::vector<SemanticToken>& tokens) {
  std::vector<uint32_t> out;
  out.reserve(tokens.size() * 5);
  uint32_t line = 0;
  uint32_t column = 0;
  for (const SemanticToken& t : tokens) {
    const uint32_t delta_line = t.line - line;
    const uint32_t delta_start = delta_line == 0 ? t.column - column : t.column;
    out.insert(out.end(),
               {delta_line, delta_start, t.length, static_cast<uint32_t>(t.type), t.modifiers});
    line = t.line;
    column = t.column;
  }
  return out;
}

std::vector<TokenEdit> token_edits(const std::vector<uint32_t>& before,
                                   const std::vector<uint32_t>& after) {
  if (before == after) return {};
  size_t prefix = 0;
  while (prefix < before.size() && prefix < after.size() && before[prefix] == after[prefix]) {
    ++prefix;
  }
  size_t suffix = 0;
  while (suffix < before.size() - prefix && suffix < after.size() - prefix &&
         before[before.size() - 1 - suffix] == after[after.size() - 1 - suffix]) {
    ++suffix;
  }
  TokenEdit edit;
  edit.start = static_cast<uint32_t>(prefix);
  edit.delete_count = static_cast<uint32_t>(before.size() - prefix - suffix);
  edit.data.assign(after.begin() + static_cast<std::ptrdiff_t>(prefix),
                   after.end() - static_cast<std::ptrdiff_t>(suffix));
  return {edit};
}

std::string SemanticTokensCache::remember(const std::string& uri, std::vector<uint32_t> data) {
  Last& last = last_[uri];
  last.id = std::to_string(next_id_++);
  last.data = std::move(data);
  return last.id;
}

json SemanticTokensCache::full(const std::string& uri, const Analysis& analysis,
                               Encoding encoding) {
  std::vector<uint32_t> data = encode_tokens(semantic_tokens(analysis, encoding));
  json out{{"data", data}};
  out["resultId"] = remember(uri, std::move(data));
  return out;
}

json SemanticTokensCache::delta(const std::string& uri, const std::string& previous_result_id,
                                const Analysis& analysis, Encoding encoding) {
  const auto it = last_.find(uri);
  if (it == last_.end() || it->second.id != previous_result_id) {
    return full(uri, analysis, encoding);
  }
  std::vector<uint32_t> data = encode_tokens(semantic_tokens(analysis, encoding));
  json out{{"edits", to_json(token_edits(it->second.data, data))}};
  out["resultId"] = remember(uri, std::move(data));
  return out;
}

json SemanticTokensCache::range(const Analysis& analysis, ByteRange range, Encoding encoding) {
  return json{{"data", encode_tokens(semantic_tokens(analysis, encoding, range))}};
}

}  // namespace yagi::lsp
