#include "workspace.hpp"

#include "uri.hpp"

namespace yagi::lsp {

Document& Workspace::open(const std::string& uri, int version, std::string text) {
  auto doc = std::make_unique<Document>(uri, path_of_uri(uri), version, std::move(text));
  Document& ref = *doc;
  documents_[uri] = std::move(doc);
  changed();
  return ref;
}

void Workspace::close(const std::string& uri) {
  documents_.erase(uri);
  cache_.erase(uri);
  changed();
}

Document* Workspace::find(const std::string& uri) {
  const auto it = documents_.find(uri);
  return it == documents_.end() ? nullptr : it->second.get();
}

std::vector<Document*> Workspace::documents() {
  std::vector<Document*> out;
  for (const auto& [uri, doc] : documents_) out.push_back(doc.get());
  return out;
}

std::vector<const Document*> Workspace::documents() const {
  std::vector<const Document*> out;
  for (const auto& [uri, doc] : documents_) out.push_back(doc.get());
  return out;
}

std::vector<Document*> Workspace::dependents(const std::string& path) {
  std::vector<Document*> out;
  for (const auto& [uri, cached] : cache_) {
    Document* doc = find(uri);
    if (doc == nullptr || doc->path() == path || !cached.analysis) continue;
    const SourceManager& sources = cached.analysis->program.sources;
    for (FileId id = 0; id < sources.size(); ++id) {
      if (sources.file(id).path == path) {
        out.push_back(doc);
        break;
      }
    }
  }
  return out;
}

std::map<std::string, std::string> Workspace::open_texts() const {
  std::map<std::string, std::string> out;
  for (const auto& [uri, doc] : documents_) out[doc->path()] = doc->text();
  return out;
}

const Analysis& Workspace::analysis(const Document& document) {
  Cached& cached = cache_[document.uri()];
  if (cached.analysis && cached.generation == generation_) return *cached.analysis;
  std::map<std::string, const Document*> open;
  for (const auto& [uri, doc] : documents_) open[doc->path()] = doc.get();
  cached.analysis.reset();  // the old one goes first: two of them at once double the peak
  cached.analysis = analyze(document, open, lint_config_);
  cached.generation = generation_;
  return *cached.analysis;
}

}  // namespace yagi::lsp
