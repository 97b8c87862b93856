#include "server.hpp"

#include <algorithm>
#include <filesystem>

#include "code_actions.hpp"
#include "code_lens.hpp"
#include "completion.hpp"
#include "cross_file.hpp"
#include "folding.hpp"
#include "formatting.hpp"
#include "hover.hpp"
#include "inlay_hints.hpp"
#include "navigation.hpp"
#include "rename.hpp"
#include "selection_range.hpp"
#include "signature_help.hpp"
#include "symbols.hpp"
#include "uri.hpp"
#include "workspace_symbols.hpp"

namespace yagi::lsp {
namespace {

using protocol::ErrorCode;
using protocol::RequestError;

Encoding to_core(protocol::PositionEncoding encoding) {
  switch (encoding) {
    case protocol::PositionEncoding::kUtf8:
      return Encoding::kUtf8;
    case protocol::PositionEncoding::kUtf16:
      return Encoding::kUtf16;
    case protocol::PositionEncoding::kUtf32:
      return Encoding::kUtf32;
  }
  return Encoding::kUtf16;
}

const json& text_document(const json& params) {
  if (!params.is_object() || !params.contains("textDocument") ||
      !params["textDocument"].is_object()) {
    throw RequestError(ErrorCode::kInvalidParams, "params.textDocument is missing");
  }
  return params["textDocument"];
}

/// The workspace roots (`workspaceFolders`, else `rootUri`, else `rootPath`) and whether
/// the client takes `documentChanges` in a WorkspaceEdit.
void read_workspace_params(const json& params, std::vector<std::string>& roots,
                           bool& document_changes) {
  roots.clear();
  const auto folders = params.find("workspaceFolders");
  if (folders != params.end() && folders->is_array()) {
    for (const json& folder : *folders) {
      if (folder.is_object() && folder.contains("uri") && folder["uri"].is_string()) {
        roots.push_back(path_of_uri(folder["uri"].get<std::string>()));
      }
    }
  }
  if (roots.empty() && params.contains("rootUri") && params["rootUri"].is_string()) {
    roots.push_back(path_of_uri(params["rootUri"].get<std::string>()));
  }
  if (roots.empty() && params.contains("rootPath") && params["rootPath"].is_string()) {
    roots.push_back(params["rootPath"].get<std::string>());
  }
  std::erase_if(roots, [](const std::string& root) { return root.empty() || root[0] != '/'; });
  const json* caps = &params;
  for (const char* key : {"capabilities", "workspace", "workspaceEdit", "documentChanges"}) {
    if (!caps->is_object() || !caps->contains(key)) {
      caps = nullptr;
      break;
    }
    caps = &(*caps)[key];
  }
  document_changes = caps != nullptr && caps->is_boolean() && caps->get<bool>();
}

}  // namespace

Server::Server(protocol::Dispatcher& dispatcher)
    : dispatcher_(dispatcher), links_{default_docs_base()} {
  dispatcher_.on_initialize([this](const json& params, protocol::PositionEncoding encoding) {
    return capabilities(params, encoding);
  });
  dispatcher_.on_notification("textDocument/didOpen", [this](const json& p) { did_open(p); });
  dispatcher_.on_notification("textDocument/didChange", [this](const json& p) { did_change(p); });
  dispatcher_.on_notification("textDocument/didClose", [this](const json& p) { did_close(p); });

  dispatcher_.on_request("textDocument/hover", [this](const json& p) {
    const Document& doc = document(p);
    const StateLookup state = commands_.state_for(doc);
    return hover(workspace_.analysis(doc), offset(doc, p), encoding_, &state);
  });
  dispatcher_.on_request("textDocument/codeLens", [this](const json& p) {
    const Document& doc = document(p);
    return code_lenses(workspace_.analysis(doc), doc.uri(), encoding_);
  });
  dispatcher_.on_request("textDocument/definition", [this](const json& p) {
    const Document& doc = document(p);
    return definition(workspace_.analysis(doc), offset(doc, p), encoding_);
  });
  dispatcher_.on_request("textDocument/references", [this](const json& p) {
    const Document& doc = document(p);
    bool include_declaration = true;
    if (p.contains("context")) {
      include_declaration = p["context"].value("includeDeclaration", true);
    }
    return workspace_references(workspace_, index_, doc, offset(doc, p), include_declaration,
                                encoding_);
  });
  dispatcher_.on_request("textDocument/documentHighlight", [this](const json& p) {
    const Document& doc = document(p);
    return document_highlight(workspace_.analysis(doc), offset(doc, p), encoding_);
  });
  dispatcher_.on_request("textDocument/documentSymbol", [this](const json& p) {
    return document_symbols(workspace_.analysis(document(p)), encoding_);
  });
  dispatcher_.on_request("textDocument/foldingRange", [this](const json& p) {
    return folding_ranges(workspace_.analysis(document(p)), encoding_);
  });
  dispatcher_.on_request("textDocument/completion", [this](const json& p) {
    const Document& doc = document(p);
    return completion(workspace_.analysis(doc), offset(doc, p), encoding_);
  });
  dispatcher_.on_request("textDocument/formatting", [this](const json& p) {
    return format_document(document(p), p.value("options", json::object()), encoding_);
  });
  dispatcher_.on_request("textDocument/semanticTokens/full", [this](const json& p) {
    const Document& doc = document(p);
    return semantic_tokens_.full(doc.uri(), workspace_.analysis(doc), encoding_);
  });
  dispatcher_.on_request("textDocument/semanticTokens/full/delta", [this](const json& p) {
    const Document& doc = document(p);
    return semantic_tokens_.delta(doc.uri(), p.value("previousResultId", std::string()),
                                  workspace_.analysis(doc), encoding_);
  });
  dispatcher_.on_request("textDocument/semanticTokens/range", [this](const json& p) {
    const Document& doc = document(p);
    if (!p.contains("range")) {
      throw RequestError(ErrorCode::kInvalidParams, "params.range is missing");
    }
    const ByteRange bytes{
        doc.lines().offset(doc.text(), from_position(p["range"].at("start")), encoding_),
        doc.lines().offset(doc.text(), from_position(p["range"].at("end")), encoding_)};
    return SemanticTokensCache::range(workspace_.analysis(doc), bytes, encoding_);
  });
  dispatcher_.on_request("textDocument/selectionRange", [this](const json& p) {
    const Document& doc = document(p);
    if (!p.contains("positions") || !p["positions"].is_array()) {
      throw RequestError(ErrorCode::kInvalidParams, "params.positions is missing");
    }
    return selection_ranges(doc, p["positions"], encoding_);
  });
  dispatcher_.on_request("textDocument/signatureHelp", [this](const json& p) {
    const Document& doc = document(p);
    return signature_help(workspace_.analysis(doc), doc, offset(doc, p));
  });
  dispatcher_.on_request("textDocument/rangeFormatting", [this](const json& p) {
    const Document& doc = document(p);
    return format_document_range(doc, byte_range(doc, p), p.value("options", json::object()),
                                 encoding_);
  });
  dispatcher_.on_request("textDocument/codeAction", [this](const json& p) {
    const Document& doc = document(p);
    const ByteRange range = byte_range(doc, p);
    CodeActionKinds kinds;
    if (p.contains("context") && p["context"].contains("only")) {
      kinds.only = p["context"]["only"].get<std::vector<std::string>>();
    }
    return code_actions(workspace_.analysis(doc), doc, range, kinds, links_, encoding_);
  });
  dispatcher_.on_request("textDocument/inlayHint", [this](const json& p) {
    const Document& doc = document(p);
    const ByteRange range = byte_range(doc, p);
    if (!settings_.inlay_hints) return json::array();
    return inlay_hints(workspace_.analysis(doc), range, encoding_);
  });
  dispatcher_.on_notification("workspace/didChangeConfiguration",
                              [this](const json& p) { did_change_configuration(p); });
  dispatcher_.on_request("textDocument/prepareRename", [this](const json& p) {
    const Document& doc = document(p);
    return prepare_rename(workspace_.analysis(doc), offset(doc, p), encoding_);
  });
  dispatcher_.on_request("textDocument/rename", [this](const json& p) {
    const Document& doc = document(p);
    return rename(workspace_, index_, doc, offset(doc, p), p.at("newName").get<std::string>(),
                  encoding_, client_document_changes_);
  });
  dispatcher_.on_request("workspace/symbol", [this](const json& p) {
    return workspace_symbols(workspace_, index_, p.value("query", std::string()), encoding_);
  });
  dispatcher_.on_notification("initialized", [this](const json&) { start_workspace_scan(); });
  dispatcher_.on_notification("workspace/didChangeWatchedFiles",
                              [this](const json& p) { did_change_watched_files(p); });
  dispatcher_.on_notification("textDocument/didSave", [this](const json& p) {
    index_.update(path_of_uri(text_document(p).at("uri").get<std::string>()));
  });
}

json Server::capabilities(const json& params, protocol::PositionEncoding encoding) {
  encoding_ = to_core(encoding);
  const json options = params.value("initializationOptions", json::object());
  if (options.is_object() && options.contains("docsBaseUrl")) {
    links_.base = options["docsBaseUrl"].get<std::string>();
    if (!links_.base.empty() && links_.base.back() != '/') links_.base += '/';
  }
  if (options.is_object() && options.contains("diagnosticsDelay") &&
      options["diagnosticsDelay"].is_number_integer()) {
    diagnostics_delay_ = std::chrono::milliseconds(
        std::clamp<int64_t>(options["diagnosticsDelay"].get<int64_t>(), 0, 10000));
  }
  if (params.contains("rootUri") && params["rootUri"].is_string()) {
    root_path_ = path_of_uri(params["rootUri"].get<std::string>());
  }
  apply_settings(parse_settings(options, Settings{}));
  commands_.initialize(params, encoding_);
  read_workspace_params(params, workspace_roots_, client_document_changes_);
  return json{{"textDocumentSync", {{"openClose", true}, {"change", 2}, {"save", true}}},
              {"hoverProvider", true},
              {"definitionProvider", true},
              {"referencesProvider", true},
              {"documentHighlightProvider", true},
              {"documentSymbolProvider", true},
              {"foldingRangeProvider", true},
              {"documentFormattingProvider", true},
              {"completionProvider", {{"triggerCharacters", {"$"}}}},
              {"semanticTokensProvider", semantic_tokens_options()},
              {"selectionRangeProvider", true},
              {"signatureHelpProvider", signature_help_options()},
              {"documentRangeFormattingProvider", true},
              {"codeActionProvider",
               {{"codeActionKinds", {std::string(kQuickFixKind), std::string(kFixAllKind)}}}},
              {"inlayHintProvider", true},
              {"renameProvider", {{"prepareProvider", true}}},
              {"workspaceSymbolProvider", true},
              {"codeLensProvider", {{"resolveProvider", false}}},
              {"executeCommandProvider", {{"commands", Commands::names()}}}};
}

Document& Server::document(const json& params) {
  const std::string uri = text_document(params).at("uri").get<std::string>();
  Document* doc = workspace_.find(uri);
  if (doc == nullptr) throw RequestError(ErrorCode::kInvalidParams, "document not open: " + uri);
  return *doc;
}

uint32_t Server::offset(const Document& document, const json& params) const {
  if (!params.contains("position")) {
    throw RequestError(ErrorCode::kInvalidParams, "params.position is missing");
  }
  return document.lines().offset(document.text(), from_position(params["position"]), encoding_);
}

ByteRange Server::byte_range(const Document& document, const json& params) const {
  if (!params.contains("range") || !params["range"].is_object()) {
    throw RequestError(ErrorCode::kInvalidParams, "params.range is missing");
  }
  const json& range = params["range"];
  const LineIndex& lines = document.lines();
  uint32_t begin = lines.offset(document.text(), from_position(range.at("start")), encoding_);
  uint32_t end = lines.offset(document.text(), from_position(range.at("end")), encoding_);
  if (end < begin) std::swap(begin, end);
  return ByteRange{begin, end};
}

void Server::apply_settings(const SettingsUpdate& update) {
  for (const std::string& problem : update.problems) {
    dispatcher_.notify("window/showMessage",
                       {{"type", 2}, {"message", "yagi-lsp: setting ignored: " + problem}});
  }
  settings_ = update.settings;
  commands_.configure(settings_);
  std::optional<std::string> config = settings_.lint_config_path;
  if (config && !root_path_.empty() && std::filesystem::path(*config).is_relative()) {
    config = (std::filesystem::path(root_path_) / *config).lexically_normal().string();
  }
  workspace_.set_lint_config(config);
  config_errors_.clear();  // show a configuration error again after a settings change
}

void Server::did_change_configuration(const json& params) {
  const json section = configuration_section(params);
  if (section.is_null()) return;
  apply_settings(parse_settings(section, settings_));
  for (Document* doc : workspace_.documents()) publish(*doc);
}

void Server::report_config_error(const Analysis& analysis) {
  if (analysis.config_error.empty() || !config_errors_.insert(analysis.config_error).second) {
    return;
  }
  dispatcher_.notify("window/showMessage",
                     {{"type", 2},
                      {"message",
                       "yagi-lsp: the lint configuration cannot be used, so the "
                       "default rules apply: " +
                           analysis.config_error}});
}

void Server::did_open(const json& params) {
  const json& td = text_document(params);
  Document& doc = workspace_.open(td.at("uri").get<std::string>(), td.value("version", 0),
                                  td.at("text").get<std::string>());
  publish(doc);
  publish_dependents(doc.path());  // the buffer may differ from the disk they read before
}

void Server::did_change(const json& params) {
  Document& doc = document(params);
  std::vector<LspDiagnostic>& shown = published_[doc.uri()];
  bool touched = false;
  for (const json& change : params.at("contentChanges")) {
    std::optional<TextRange> range;
    if (change.contains("range")) {
      range = TextRange{from_position(change["range"].at("start")),
                        from_position(change["range"].at("end"))};
    }
    const std::optional<ByteEdit> edit =
        doc.apply_change(range, change.at("text").get<std::string>(), encoding_);
    const size_t before = shown.size();
    std::vector<LspDiagnostic> kept;
    for (LspDiagnostic& d : shown) {
      if (!edit) break;  // the whole text was replaced: nothing old still applies
      if (const std::optional<ByteRange> moved = shift_through(d.bytes, *edit)) {
        d.bytes = *moved;
        kept.push_back(std::move(d));
      }
    }
    // An edit that replaced everything or touched a shown finding changes what is shown.
    touched = touched || !edit || kept.size() < before;
    shown = std::move(kept);
  }
  doc.set_version(text_document(params).value("version", doc.version()));
  workspace_.changed();
  if (diagnostics_delay_.count() > 0) publish_syntax_now(doc, touched);
  schedule_publish(doc);
  for (Document* other : workspace_.dependents(doc.path())) schedule_publish(*other);
}

void Server::publish_dependents(const std::string& path) {
  for (Document* other : workspace_.dependents(path)) publish(*other);
}

void Server::schedule_publish(const Document& document) {
  if (diagnostics_delay_.count() == 0) {
    publish(document);
    return;
  }
  const std::string uri = document.uri();
  dispatcher_.timers().schedule("diagnostics " + uri, diagnostics_delay_, [this, uri] {
    // A closed document has no timer left (did_close cancels it); look it up regardless.
    if (const Document* doc = workspace_.find(uri)) publish(*doc);
  });
}

void Server::publish_syntax_now(const Document& document, bool touched) {
  std::vector<LspDiagnostic>& published = published_[document.uri()];
  std::vector<LspDiagnostic> fresh = syntax_diagnostics(document, links_, encoding_);
  std::vector<const LspDiagnostic*> old_syntax;
  for (const LspDiagnostic& d : published) {
    if (d.syntax) old_syntax.push_back(&d);
  }
  // Editors move the markers they show with the text, so when the syntax errors are the
  // ones already shown (moved by the edit, none of them touched) there is nothing new to say
  // before the analysis.
  const bool same = std::equal(fresh.begin(), fresh.end(), old_syntax.begin(), old_syntax.end(),
                               [](const LspDiagnostic& x, const LspDiagnostic* y) {
                                 return x.bytes == y->bytes && x.body == y->body;
                               });
  if (!touched && same) return;
  for (LspDiagnostic& d : published) {
    if (!d.syntax) fresh.push_back(std::move(d));
  }
  std::stable_sort(fresh.begin(), fresh.end(), [](const LspDiagnostic& a, const LspDiagnostic& b) {
    return a.bytes.begin < b.bytes.begin;
  });
  limit_diagnostics(fresh);
  published = std::move(fresh);
  send_diagnostics(document, published);
}

void Server::send_diagnostics(const Document& document,
                              const std::vector<LspDiagnostic>& diagnostics) {
  dispatcher_.notify_serialized("textDocument/publishDiagnostics",
                                publish_params(document.uri(), document.version(), diagnostics,
                                               document.lines(), document.text(), encoding_));
}

void Server::did_close(const json& params) {
  const std::string uri = text_document(params).at("uri").get<std::string>();
  const Document* doc = workspace_.find(uri);
  const std::string path = doc != nullptr ? doc->path() : std::string();
  workspace_.close(uri);
  dispatcher_.timers().cancel("diagnostics " + uri);
  published_.erase(uri);
  semantic_tokens_.forget(uri);
  dispatcher_.notify("textDocument/publishDiagnostics",
                     {{"uri", uri}, {"diagnostics", json::array()}});
  if (!path.empty()) publish_dependents(path);  // they read the file from disk now
}

void Server::start_workspace_scan() {
  if (workspace_roots_.empty()) return;
  index_.start(workspace_roots_, encoding_, [this](const ScanSummary& summary) {
    json params = {{"files", summary.files}};
    if (summary.capped) params["capped"] = summary.cap;
    dispatcher_.notify("yagi/workspaceIndexed", std::move(params));
  });
}

void Server::did_change_watched_files(const json& params) {
  for (const json& change : params.at("changes")) {
    const std::string path = path_of_uri(change.at("uri").get<std::string>());
    if (change.value("type", 0) == 3) {  // FileChangeType.Deleted
      index_.remove(path);
    } else {  // Created (1), Changed (2)
      index_.update(path);
    }
  }
}

void Server::publish(const Document& document) {
  dispatcher_.timers().cancel("diagnostics " + document.uri());
  const Analysis& analysis = workspace_.analysis(document);
  report_config_error(analysis);
  std::vector<LspDiagnostic>& published = published_[document.uri()];
  published = lsp_diagnostics(analysis, links_, encoding_);
  limit_diagnostics(published);
  send_diagnostics(document, published);
}

}  // namespace yagi::lsp
