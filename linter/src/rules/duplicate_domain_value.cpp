// L105: a domain lists the same value twice (written twice, or written and also produced by a
// `...` range). Harmless to the store, but it means the author lost track of the domain; the
// safe fix deletes the written duplicate.

#include <unordered_map>

#include "rules.hpp"

namespace yagi::lint::rules {

namespace {

/// The written duplicate with the comma before it, if only whitespace separates them.
std::optional<SourceRange> removal(const RuleContext& cx, const ast::DomainValue& value) {
  if (value.from_range) return std::nullopt;
  const std::string& text = cx.program.sources.file(value.range.file).text;
  uint32_t at = value.range.bytes.begin;
  while (at > 0 && (text[at - 1] == ' ' || text[at - 1] == '\t' || text[at - 1] == '\n' ||
                    text[at - 1] == '\r')) {
    --at;
  }
  if (at == 0 || text[at - 1] != ',') return std::nullopt;
  // A value that ends or starts a `...` range is not removable: the range needs it.
  auto is_space = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  uint32_t before = at - 1;
  while (before > 0 && is_space(text[before - 1])) --before;
  if (before >= 3 && text.compare(before - 3, 3, "...") == 0) return std::nullopt;
  uint32_t after = value.range.bytes.end;
  while (after < text.size() && is_space(text[after])) ++after;
  if (after < text.size() && text[after] == ',') {
    ++after;
    while (after < text.size() && is_space(text[after])) ++after;
    if (text.compare(after, 3, "...") == 0) return std::nullopt;
  }
  return SourceRange{value.range.file, {at - 1, value.range.bytes.end}};
}

void check(const RuleContext& cx, Reporter& out) {
  for (const ast::Item* item : cx.program.items) {
    const auto* decl = std::get_if<ast::RelationDecl>(&item->node);
    if (decl == nullptr) continue;
    for (size_t column = 0; column < decl->columns.size(); ++column) {
      std::unordered_map<std::string, const ast::DomainValue*> seen;
      for (const ast::DomainValue& v : decl->columns[column].values) {
        const auto [it, inserted] = seen.emplace(v.text, &v);
        if (inserted) continue;
        Finding& f =
            out.report(v.range, "\"" + v.text + "\" is listed twice in the domain of column " +
                                    std::to_string(column + 1) + " of " + quoted(decl->name.text) +
                                    (v.from_range ? " (this `...` range produces it again)" : ""));
        f.diagnostic.related.push_back({it->second->range, "first listed here"});
        if (auto range = removal(cx, v)) {
          f.diagnostic.fix = Fix{"remove the duplicate \"" + v.text + "\"", {{*range, ""}}};
          f.applicability = Applicability::kSafe;
        }
      }
    }
  }
}

const FunctionRule kRule{{"L105", "duplicate-domain-value", Level::kWarning, Category::kDomains,
                          "a domain lists the same value twice", "safe", false},
                         check};

}  // namespace

const Rule& duplicate_domain_value() { return kRule; }

}  // namespace yagi::lint::rules
