#include "server.hpp"

#include "code_lens.hpp"
#include "completion.hpp"
#include "folding.hpp"
#include "formatting.hpp"
#include "hover.hpp"
#include "navigation.hpp"
#include "symbols.hpp"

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
    return references(workspace_.analysis(doc), offset(doc, p), include_declaration, encoding_);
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
}

json Server::capabilities(const json& params, protocol::PositionEncoding encoding) {
  encoding_ = to_core(encoding);
  const json options = params.value("initializationOptions", json::object());
  if (options.is_object() && options.contains("docsBaseUrl")) {
    links_.base = options["docsBaseUrl"].get<std::string>();
    if (!links_.base.empty() && links_.base.back() != '/') links_.base += '/';
  }
  commands_.initialize(params, encoding_);
  return json{{"textDocumentSync", {{"openClose", true}, {"change", 2}}},
              {"hoverProvider", true},
              {"definitionProvider", true},
              {"referencesProvider", true},
              {"documentHighlightProvider", true},
              {"documentSymbolProvider", true},
              {"foldingRangeProvider", true},
              {"documentFormattingProvider", true},
              {"completionProvider", {{"triggerCharacters", {"$"}}}},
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

void Server::did_open(const json& params) {
  const json& td = text_document(params);
  Document& doc = workspace_.open(td.at("uri").get<std::string>(), td.value("version", 0),
                                  td.at("text").get<std::string>());
  publish(doc);
  publish_dependents(doc.path());  // the buffer may differ from the disk they read before
}

void Server::did_change(const json& params) {
  Document& doc = document(params);
  for (const json& change : params.at("contentChanges")) {
    std::optional<TextRange> range;
    if (change.contains("range")) {
      range = TextRange{from_position(change["range"].at("start")),
                        from_position(change["range"].at("end"))};
    }
    doc.apply_change(range, change.at("text").get<std::string>(), encoding_);
  }
  doc.set_version(text_document(params).value("version", doc.version()));
  workspace_.changed();
  publish(doc);
  publish_dependents(doc.path());
}

void Server::publish_dependents(const std::string& path) {
  for (Document* other : workspace_.dependents(path)) publish(*other);
}

void Server::did_close(const json& params) {
  const std::string uri = text_document(params).at("uri").get<std::string>();
  const Document* doc = workspace_.find(uri);
  const std::string path = doc != nullptr ? doc->path() : std::string();
  workspace_.close(uri);
  dispatcher_.notify("textDocument/publishDiagnostics",
                     {{"uri", uri}, {"diagnostics", json::array()}});
  if (!path.empty()) publish_dependents(path);  // they read the file from disk now
}

void Server::publish(const Document& document) {
  const Analysis& analysis = workspace_.analysis(document);
  dispatcher_.notify("textDocument/publishDiagnostics",
                     {{"uri", document.uri()},
                      {"version", document.version()},
                      {"diagnostics", to_lsp_diagnostics(analysis, links_, encoding_)}});
}

}  // namespace yagi::lsp
