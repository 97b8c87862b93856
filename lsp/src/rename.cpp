#include "rename.hpp"

#include <algorithm>
#include <filesystem>
#include <map>

#include "cross_file.hpp"
#include "lookup.hpp"
#include "protocol/jsonrpc.hpp"
#include "uri.hpp"
#include "yagi/syntax/keywords.hpp"

namespace yagi::lsp {
namespace {

using protocol::ErrorCode;
using protocol::RequestError;
using sema::SymbolKind;

[[noreturn]] void refuse(const std::string& message) {
  throw RequestError(ErrorCode::kRequestFailed, message);
}

bool is_word_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '-';
}

/// The word (letters, digits, `_`, `-`) around `offset`.
std::string_view word_at(std::string_view text, uint32_t offset) {
  size_t begin = std::min<size_t>(offset, text.size());
  size_t end = begin;
  while (begin > 0 && is_word_char(text[begin - 1])) --begin;
  while (end < text.size() && is_word_char(text[end])) ++end;
  return text.substr(begin, end - begin);
}

std::string noun(SymbolKind kind) {
  switch (kind) {
    case SymbolKind::kFluent:
      return "fluent";
    case SymbolKind::kFact:
      return "fact";
    case SymbolKind::kAction:
      return "action";
    case SymbolKind::kProcedure:
      return "procedure";
    case SymbolKind::kEvent:
      return "exogenous event";
    case SymbolKind::kParameter:
      return "parameter";
    case SymbolKind::kExternal:
      return "external variable";
    case SymbolKind::kLocal:
      return "local variable";
    case SymbolKind::kGlobal:
      return "global variable";
    case SymbolKind::kBinder:
      return "bound variable";
  }
  return "symbol";
}

/// "common.y:3:8" (1-based line and byte column, as `yagi check` prints).
std::string where(const Analysis& analysis, const SourceRange& range) {
  if (!range.valid()) return "?";
  const Position p = analysis.program.sources.start_of(range);
  return std::filesystem::path(analysis.program.sources.file(range.file).path).filename().string() +
         ":" + std::to_string(p.line) + ":" + std::to_string(p.column);
}

bool within(const SourceRange& inner, const SourceRange& outer) {
  return inner.file == outer.file && outer.bytes.begin <= inner.bytes.begin &&
         inner.bytes.end <= outer.bytes.end;
}

/// Where a variable is visible: its declaration or statement (nullopt: everywhere, a global).
std::optional<SourceRange> scope_of(const Analysis& analysis, const sema::Symbol& symbol) {
  if (symbol.kind == SymbolKind::kGlobal) return std::nullopt;
  for (const ast::Item* item : analysis.program.items) {
    const SourceRange range = item_range(*item);
    const ast::NodeId id = std::visit([](const auto& node) { return node.id; }, item->node);
    if (symbol.scope_owner != ast::kNoNode ? id == symbol.scope_owner
                                           : within(symbol.range, range)) {
      return range;
    }
  }
  return SourceRange{};  // not found: an empty scope
}

/// `symbol` occurs inside `scope`.
bool occurs_in(const Analysis& analysis, sema::SymbolId symbol, const SourceRange& scope) {
  for (ast::NodeId id : analysis.model.occurrences(symbol)) {
    const SourceRange* range = analysis.model.occurrence_range(id);
    if (range != nullptr && within(*range, scope)) return true;
  }
  return false;
}

void check_variable_clash(const Analysis& analysis, sema::SymbolId renamed,
                          const std::string& name) {
  const sema::Symbol& s = analysis.model.symbol(renamed);
  const std::optional<SourceRange> s_scope = scope_of(analysis, s);
  const std::vector<sema::Symbol>& symbols = analysis.model.symbols();
  for (sema::SymbolId id = 0; id < symbols.size(); ++id) {
    const sema::Symbol& t = symbols[id];
    if (id == renamed || !sema::is_variable_kind(t.kind) || t.name != name) continue;
    const std::optional<SourceRange> t_scope = scope_of(analysis, t);
    bool clash = false;
    if (!s_scope && t_scope) {
      clash = occurs_in(analysis, renamed, *t_scope);  // the global would be captured
    } else if (s_scope && !t_scope) {
      clash = occurs_in(analysis, id, *s_scope);  // the global's uses would be captured
    } else if (s_scope && t_scope) {
      clash = *s_scope == *t_scope;
    } else {
      clash = true;
    }
    if (clash) {
      refuse("cannot rename to `$" + name + "`: it would clash with the " + noun(t.kind) + " `$" +
             name + "` at " + where(analysis, t.range));
    }
  }
}

void check_clash(const Analysis& analysis, sema::SymbolId renamed, const std::string& name) {
  const sema::Symbol& s = analysis.model.symbol(renamed);
  const sema::SemanticModel& m = analysis.model;
  const auto report = [&](const std::string& what, const ast::Name& other) {
    refuse("cannot rename to `" + name + "`: " + what + " `" + name + "` is already declared at " +
           where(analysis, other.range));
  };
  switch (s.kind) {
    case SymbolKind::kFluent:
    case SymbolKind::kFact:
      if (const ast::RelationDecl* r = m.relation(name)) {
        report(r->is_fact ? "the fact" : "the fluent", r->name);
      }
      return;
    case SymbolKind::kAction:
    case SymbolKind::kProcedure:
      if (const ast::ActionDecl* a = m.action(name)) report("the action", a->name);
      if (const ast::ProcDecl* p = m.procedure(name)) report("the procedure", p->name);
      return;
    case SymbolKind::kEvent:
      if (const ast::EventDecl* e = m.event(name)) report("the exogenous event", e->name);
      return;
    default:
      check_variable_clash(analysis, renamed, name);
      return;
  }
}

/// The open document holding `path`, or nullptr.
const Document* open_document(const Workspace& workspace, const std::string& path) {
  for (const Document* doc : workspace.documents()) {
    if (std::filesystem::path(doc->path()).lexically_normal().string() == path) return doc;
  }
  return nullptr;
}

}  // namespace

std::string invalid_name_reason(const std::string& name, bool variable) {
  const std::string shown = (variable ? "$" : "") + name;
  if (name.empty()) return "the new name is empty";
  bool identifier = (name[0] >= 'a' && name[0] <= 'z') || (name[0] >= 'A' && name[0] <= 'Z');
  for (char c : name) {
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_')) {
      identifier = false;
    }
  }
  if (!identifier) {
    return "`" + shown + "` is not a valid name: " + (variable ? "after `$`, a name " : "a name ") +
           "starts with a letter, followed by letters, digits or `_`";
  }
  if (!variable && syntax::is_keyword(name)) return "`" + name + "` is a reserved word";
  return "";
}

json prepare_rename(const Analysis& analysis, uint32_t offset, Encoding encoding) {
  const std::optional<OccurrenceAt> at = occurrence_at(analysis, offset);
  if (!at) {
    const std::string_view word = word_at(analysis.source().text, offset);
    if (!word.empty() && syntax::is_keyword(word)) {
      refuse("`" + std::string(word) +
             "` is a keyword; only relations, actions, procedures, events and variables can be "
             "renamed");
    }
    return nullptr;
  }
  if (!at->symbol->range.valid()) return nullptr;
  return json{{"range", to_range(analysis.source(), at->range.bytes, encoding)},
              {"placeholder", std::string(analysis.source().slice(at->range.bytes))}};
}

json rename(Workspace& workspace, const WorkspaceIndex& index, const Document& document,
            uint32_t offset, const std::string& new_name, Encoding encoding,
            bool document_changes) {
  const Analysis& analysis = workspace.analysis(document);
  const std::optional<OccurrenceAt> at = occurrence_at(analysis, offset);
  if (!at || !at->symbol->range.valid()) {
    refuse("there is no relation, action, procedure, event or variable to rename here");
  }
  const sema::Symbol& symbol = *at->symbol;
  const bool variable = sema::is_variable_kind(symbol.kind);
  std::string name = new_name;
  if (variable && !name.empty() && name[0] == '$') name.erase(0, 1);
  if (const std::string why = invalid_name_reason(name, variable); !why.empty()) refuse(why);

  const SymbolKey key = key_of(analysis, symbol);
  const ProgramSet programs = programs_sharing(workspace, index, document, key);
  if (name != symbol.name) {
    for (const Analysis* program : programs.analyses) {
      if (const std::optional<sema::SymbolId> id = find_symbol(*program, key)) {
        check_clash(*program, *id, name);
      }
    }
  }

  // Edits by path; each occurrence is the name, or for a variable `$name` (or the name).
  std::map<std::string, std::pair<const SourceFile*, json>> edits;
  for (const SymbolOccurrence& o : occurrences(programs, key)) {
    const std::string_view written = o.file->slice(o.bytes);
    std::string replacement;
    if (written == symbol.name) {
      replacement = name;
    } else if (variable && written == "$" + symbol.name) {
      replacement = "$" + name;
    } else {
      throw RequestError(ErrorCode::kInternalError, "unexpected text `" + std::string(written) +
                                                        "` at an occurrence of `" + symbol.name +
                                                        "`");
    }
    auto& [file, list] = edits[o.file->path];
    file = o.file;
    if (list.is_null()) list = json::array();
    list.push_back({{"range", to_range(*o.file, o.bytes, encoding)}, {"newText", replacement}});
  }

  for (auto& [path, entry] : edits) {
    std::sort(entry.second.begin(), entry.second.end(), [](const json& a, const json& b) {
      const json& x = a["range"]["start"];
      const json& y = b["range"]["start"];
      return std::make_pair(x["line"].get<uint32_t>(), x["character"].get<uint32_t>()) <
             std::make_pair(y["line"].get<uint32_t>(), y["character"].get<uint32_t>());
    });
  }
  json out = json::object();
  if (document_changes) {
    json changes = json::array();
    for (const auto& [path, entry] : edits) {
      const Document* doc = open_document(workspace, path);
      changes.push_back({{"textDocument",
                          {{"uri", doc != nullptr ? doc->uri() : uri_of_path(path)},
                           {"version", doc != nullptr ? json(doc->version()) : json(nullptr)}}},
                         {"edits", entry.second}});
    }
    out["documentChanges"] = std::move(changes);
  } else {
    json changes = json::object();
    for (const auto& [path, entry] : edits) {
      const Document* doc = open_document(workspace, path);
      changes[doc != nullptr ? doc->uri() : uri_of_path(path)] = entry.second;
    }
    out["changes"] = std::move(changes);
  }
  return out;
}

}  // namespace yagi::lsp
