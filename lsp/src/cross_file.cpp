#include "cross_file.hpp"

#include <cstdint>
#include <set>
#include <tuple>
#include <utility>

#include "lookup.hpp"
#include "protocol/log.hpp"
#include "uri.hpp"
#include "yagi/frontend/overlay_loader.hpp"

namespace yagi::lsp {
namespace {

/// A workspace file that is not open, analysed as the root of its program (no lint).
std::unique_ptr<Analysis> analyze_path(const std::string& path,
                                       const std::vector<const Document*>& open) {
  frontend::FileSystemLoader disk;
  frontend::OverlayLoader overlay(disk);
  for (const Document* doc : open) overlay.set(doc->path(), doc->text());
  auto result = std::make_unique<Analysis>();
  result->program = frontend::load_program(path, overlay);
  DiagnosticList ignored = result->program.diagnostics;
  if (result->program.loaded) result->model = sema::analyze(result->program, ignored);
  return result;
}

/// The paths the root file of an analysis includes.
std::vector<std::string> root_includes(const Analysis& analysis) {
  std::vector<std::string> out;
  if (analysis.file >= analysis.program.files.size()) return out;
  frontend::FileSystemLoader loader;
  for (const ast::Item& item : analysis.program.files[analysis.file].items) {
    if (const auto* inc = std::get_if<ast::IncludeDirective>(&item.node)) {
      if (!inc->path.empty()) out.push_back(loader.resolve(analysis.source().path, inc->path));
    }
  }
  return out;
}

}  // namespace

SymbolKey key_of(const Analysis& analysis, const sema::Symbol& symbol) {
  SymbolKey key{symbol.kind, symbol.name, {}, symbol.range.bytes};
  if (symbol.range.valid() && symbol.range.file < analysis.program.sources.size()) {
    key.path = analysis.program.sources.file(symbol.range.file).path;
  }
  return key;
}

std::optional<sema::SymbolId> find_symbol(const Analysis& analysis, const SymbolKey& key) {
  const std::vector<sema::Symbol>& symbols = analysis.model.symbols();
  for (sema::SymbolId id = 0; id < symbols.size(); ++id) {
    const sema::Symbol& s = symbols[id];
    if (s.kind != key.kind || s.name != key.name) continue;
    if (key.kind == sema::SymbolKind::kGlobal) return id;
    if (!s.range.valid() || s.range.bytes != key.bytes) continue;
    if (analysis.program.sources.file(s.range.file).path == key.path) return id;
  }
  return std::nullopt;
}

ProgramSet programs_sharing(Workspace& workspace, const WorkspaceIndex& index,
                            const Document& document, const SymbolKey& key, size_t max_programs) {
  ProgramSet out;
  const Analysis& own = workspace.analysis(document);
  out.analyses.push_back(&own);
  if (key.path.empty()) return out;
  const std::vector<const Document*> open = std::as_const(workspace).documents();
  std::map<std::string, std::vector<std::string>> overrides;
  std::map<std::string, const Document*> open_by_path;
  for (const Document* doc : open) {
    const Analysis& a = workspace.analysis(*doc);
    if (!a.program.loaded) continue;
    overrides[a.source().path] = root_includes(a);
    open_by_path[a.source().path] = doc;
  }
  // (The declaring file's own program is part of every includer's, so it is not searched.)
  const std::vector<std::string> roots = index.includers(key.path, overrides);
  for (const std::string& root : roots) {
    if (out.analyses.size() >= max_programs) {
      protocol::log_line("searched " + std::to_string(max_programs) + " of the " +
                         std::to_string(roots.size() + 1) + " programs that include " + key.path);
      break;
    }
    if (root == own.source().path) continue;
    const auto it = open_by_path.find(root);
    if (it != open_by_path.end()) {
      out.analyses.push_back(&workspace.analysis(*it->second));
    } else {
      out.owned.push_back(analyze_path(root, open));
      if (!out.owned.back()->program.loaded) {
        out.owned.pop_back();
        continue;
      }
      out.analyses.push_back(out.owned.back().get());
    }
  }
  return out;
}

std::vector<SymbolOccurrence> occurrences(const ProgramSet& programs, const SymbolKey& key) {
  std::vector<SymbolOccurrence> out;
  std::set<std::tuple<std::string, uint32_t, uint32_t>> seen;
  for (const Analysis* analysis : programs.analyses) {
    const std::optional<sema::SymbolId> symbol = find_symbol(*analysis, key);
    if (!symbol) continue;
    const sema::Symbol& s = analysis->model.symbol(*symbol);
    for (ast::NodeId id : analysis->model.occurrences(*symbol)) {
      const SourceRange* range = analysis->model.occurrence_range(id);
      if (range == nullptr || !range->valid()) continue;
      const SourceFile& file = analysis->program.sources.file(range->file);
      if (!seen.emplace(file.path, range->bytes.begin, range->bytes.end).second) continue;
      out.push_back(SymbolOccurrence{&file, range->bytes, *range == s.range});
    }
  }
  return out;
}

json workspace_references(Workspace& workspace, const WorkspaceIndex& index,
                          const Document& document, uint32_t offset, bool include_declaration,
                          Encoding encoding) {
  const Analysis& analysis = workspace.analysis(document);
  const std::optional<OccurrenceAt> at = occurrence_at(analysis, offset);
  if (!at) return nullptr;
  const SymbolKey key = key_of(analysis, *at->symbol);
  const ProgramSet programs = programs_sharing(workspace, index, document, key, 1000);
  json out = json::array();
  for (const SymbolOccurrence& o : occurrences(programs, key)) {
    if (!include_declaration && o.declaration) continue;
    out.push_back(
        {{"uri", uri_of_path(o.file->path)}, {"range", to_range(*o.file, o.bytes, encoding)}});
  }
  return out;
}

}  // namespace yagi::lsp
