#include "diagnostics.hpp"

#include <cctype>
#include <filesystem>

#include "uri.hpp"

namespace yagi::lsp {
namespace {

int lsp_severity(Severity severity) {
  switch (severity) {
    case Severity::kError:
      return 1;
    case Severity::kWarning:
      return 2;
    case Severity::kInfo:
      return 3;
    case Severity::kHint:
      return 4;
  }
  return 1;
}

std::string lower(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

}  // namespace

std::string DocsLinks::href(const std::string& code, const std::string& name) const {
  if (base.empty() || code.empty()) return {};
  if (code.front() == 'L') return base + "rules/" + code + ".md";
  return base + "diagnostics.md#" + lower(code) + "-" + name;
}

std::string default_docs_base() {
#ifdef YAGI_SOURCE_DIR
  const std::filesystem::path docs = std::filesystem::path(YAGI_SOURCE_DIR) / "docs";
  std::error_code error;
  if (std::filesystem::is_regular_file(docs / "diagnostics.md", error)) {
    return uri_of_path(docs.string()) + "/";
  }
#endif
  return {};
}

json to_lsp_diagnostic(const Analysis& analysis, const lint::Finding& finding,
                       const DocsLinks& links, Encoding encoding) {
  const Diagnostic& d = finding.diagnostic;
  json item{{"range", to_range(analysis.source(), d.range.bytes, encoding)},
            {"severity", lsp_severity(d.severity)},
            {"code", d.code},
            {"source", "yagi"},
            {"message", d.message}};
  const std::string href = links.href(d.code, finding.rule);
  if (!href.empty()) item["codeDescription"] = {{"href", href}};
  if (!d.related.empty()) {
    json related = json::array();
    for (const RelatedLocation& r : d.related) {
      if (!r.range.valid()) continue;
      related.push_back(
          {{"location", to_location(analysis.program, r.range, encoding)}, {"message", r.message}});
    }
    item["relatedInformation"] = std::move(related);
  }
  return item;
}

json to_lsp_diagnostics(const Analysis& analysis, const DocsLinks& links, Encoding encoding) {
  json out = json::array();
  if (!analysis.program.loaded) return out;
  for (const lint::Finding& f : analysis.lint.findings) {
    if (f.diagnostic.range.file != analysis.file) continue;
    out.push_back(to_lsp_diagnostic(analysis, f, links, encoding));
  }
  return out;
}

}  // namespace yagi::lsp
