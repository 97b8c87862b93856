#include "workspace_symbols.hpp"

#include <algorithm>
#include <filesystem>
#include <set>

#include "uri.hpp"
#include "yagi/syntax/lower.hpp"

namespace yagi::lsp {
namespace {

char lower(char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; }

std::string lowered(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = lower(c);
  return out;
}

/// 0 equal, 1 prefix, 2 substring, 3 subsequence (case-insensitive).
int rank(const std::string& query, const std::string& name) {
  if (query.empty()) return 3;
  const std::string n = lowered(name);
  if (n == query) return 0;
  const size_t at = n.find(query);
  if (at == 0) return 1;
  return at != std::string::npos ? 2 : 3;
}

struct Candidate {
  int rank;
  std::string name;
  std::string uri;
  json symbol;
};

}  // namespace

bool subsequence_match(std::string_view query, std::string_view name) {
  size_t i = 0;
  for (char c : name) {
    if (i < query.size() && lower(query[i]) == lower(c)) ++i;
  }
  return i == query.size();
}

json workspace_symbols(const Workspace& workspace, const WorkspaceIndex& index,
                       const std::string& query, Encoding encoding, size_t limit) {
  const std::string q = lowered(query);
  std::vector<Candidate> found;
  const auto add = [&](const std::string& path, const std::string& uri,
                       const std::vector<IndexedSymbol>& symbols) {
    for (const IndexedSymbol& s : symbols) {
      if (!subsequence_match(q, s.name)) continue;
      json symbol = {{"name", s.name},
                     {"kind", s.kind},
                     {"location",
                      {{"uri", uri},
                       {"range", {{"start", to_position(s.start)}, {"end", to_position(s.end)}}}}},
                     {"containerName", std::filesystem::path(path).filename().string()}};
      found.push_back(Candidate{rank(q, s.name), s.name, uri, std::move(symbol)});
    }
  };
  std::set<std::string> open_paths;
  for (const Document* doc : workspace.documents()) {
    const std::string path = std::filesystem::path(doc->path()).lexically_normal().string();
    open_paths.insert(path);
    syntax::NodeIdAllocator ids;
    DiagnosticList ignored;
    const ast::File file = syntax::lower(doc->tree(), 0, ids, ignored);
    const SourceFile source{0, path, doc->text(), doc->lines()};
    add(path, doc->uri(), symbols_of(file, source, encoding));
  }
  index.visit([&](const IndexedFile& file) {
    if (open_paths.count(file.path) == 0) add(file.path, uri_of_path(file.path), file.symbols);
  });
  std::sort(found.begin(), found.end(), [](const Candidate& a, const Candidate& b) {
    return std::tie(a.rank, a.name, a.uri) < std::tie(b.rank, b.name, b.uri);
  });
  json out = json::array();
  for (size_t i = 0; i < found.size() && i < limit; ++i) out.push_back(std::move(found[i].symbol));
  return out;
}

}  // namespace yagi::lsp
