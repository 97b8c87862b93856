#include "check_mode.hpp"

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "code_lens.hpp"
#include "completion.hpp"
#include "diagnostics.hpp"
#include "folding.hpp"
#include "formatting.hpp"
#include "hover.hpp"
#include "navigation.hpp"
#include "program_state.hpp"
#include "rename.hpp"
#include "semantic_tokens.hpp"
#include "symbols.hpp"
#include "uri.hpp"
#include "workspace.hpp"

namespace yagi::lsp {

int run_check(const std::string& path, std::ostream& out, std::ostream& err) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    err << "yagi-lsp: cannot read " << path << "\n";
    return 2;
  }
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string absolute = std::filesystem::absolute(path).lexically_normal().string();
  constexpr Encoding kEncoding = Encoding::kUtf16;

  Workspace workspace;
  const Document& doc = workspace.open(uri_of_path(absolute), 0, buffer.str());
  const Analysis& analysis = workspace.analysis(doc);

  json report;
  report["diagnostics"] = to_lsp_diagnostics(analysis, DocsLinks{default_docs_base()}, kEncoding);
  report["documentSymbol"] = document_symbols(analysis, kEncoding);
  report["foldingRange"] = folding_ranges(analysis, kEncoding);
  report["formatting"] = format_document(doc, json::object(), kEncoding);
  json completions = completion(analysis, static_cast<uint32_t>(doc.text().size()), kEncoding);
  json labels = json::array();
  for (const json& item : completions["items"]) labels.push_back(item["label"]);
  report["completionAtEnd"] = labels;
  report["semanticTokens"] = encode_tokens(semantic_tokens(analysis, kEncoding));
  report["codeLens"] = code_lenses(analysis, doc.uri(), kEncoding);

  // The initial state (what hovers show before any run), or why there is none.
  ProgramStates states;
  const StateLookup state = states.state(doc.uri(), analysis, workspace.generation(), nullptr);
  json initial;
  if (state.view) {
    initial["description"] = state.view->description;
    json relations = json::object();
    const auto& schema = state.view->inspector->relations();
    for (size_t i = 0; i < schema.size(); ++i) {
      json tuples = json::array();
      for (const runtime::Tuple& tuple : state.view->snapshot.state.relation(i)) {
        tuples.push_back(tuple);
      }
      relations[schema[i].name] = std::move(tuples);
    }
    initial["relations"] = std::move(relations);
  } else {
    initial["unavailable"] = state.unavailable;
  }
  report["initialState"] = initial;

  // Hover, definition, references, highlights and prepareRename at the first occurrence of each
  // symbol.
  json symbols = json::array();
  std::set<sema::SymbolId> seen;
  for (ast::NodeId id = 1; id <= analysis.program.node_count; ++id) {
    const SourceRange* range = analysis.model.occurrence_range(id);
    if (range == nullptr || range->file != analysis.file) continue;
    const sema::Symbol* symbol = analysis.model.resolve(id);
    if (symbol == nullptr) continue;
    const auto symbol_id = static_cast<sema::SymbolId>(symbol - analysis.model.symbols().data());
    if (!seen.insert(symbol_id).second) continue;
    const uint32_t at = range->bytes.begin;
    symbols.push_back({{"at", to_position(analysis.source().position(at, kEncoding))},
                       {"name", symbol->name},
                       {"hover", hover(analysis, at, kEncoding, &state)},
                       {"definition", definition(analysis, at, kEncoding)},
                       {"references", references(analysis, at, true, kEncoding)},
                       {"documentHighlight", document_highlight(analysis, at, kEncoding)},
                       {"prepareRename", prepare_rename(analysis, at, kEncoding)}});
  }
  report["symbols"] = symbols;
  out << report.dump(2, ' ', false, json::error_handler_t::replace) << "\n";
  return 0;
}

}  // namespace yagi::lsp
