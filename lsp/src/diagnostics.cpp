#include "diagnostics.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "uri.hpp"
#include "yagi/diagnostics/codes.hpp"
#include "yagi/syntax/syntax_diagnostics.hpp"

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

namespace {

std::string core_code_name(const std::string& code) {
  for (const CodeInfo& info : all_codes()) {
    if (info.code == code) return std::string(info.name);
  }
  return code;
}

LspDiagnostic finish(ByteRange bytes, bool syntax, json item) {
  json rest = item;
  rest.erase("range");
  std::string body = rest.dump(-1, ' ', false, json::error_handler_t::replace);
  body = body.substr(1, body.size() - 2);  // without the braces
  return {bytes, syntax, std::move(item), std::move(body)};
}

json base_item(const Diagnostic& d, const std::string& name, const SourceFile& source,
               const DocsLinks& links, Encoding encoding) {
  json item{{"range", to_range(source, d.range.bytes, encoding)},
            {"severity", lsp_severity(d.severity)},
            {"code", d.code},
            {"source", "yagi"},
            {"message", d.message}};
  const std::string href = links.href(d.code, name);
  if (!href.empty()) item["codeDescription"] = {{"href", href}};
  return item;
}

}  // namespace

json to_lsp_diagnostic(const Analysis& analysis, const lint::Finding& finding,
                       const DocsLinks& links, Encoding encoding) {
  const Diagnostic& d = finding.diagnostic;
  json item = base_item(d, finding.rule, analysis.source(), links, encoding);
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

std::vector<LspDiagnostic> lsp_diagnostics(const Analysis& analysis, const DocsLinks& links,
                                           Encoding encoding) {
  std::vector<LspDiagnostic> out;
  if (!analysis.program.loaded) return out;
  for (const lint::Finding& f : analysis.lint.findings) {
    const Diagnostic& d = f.diagnostic;
    if (d.range.file != analysis.file) continue;
    out.push_back(finish(d.range.bytes, is_syntax_code(d.code),
                         to_lsp_diagnostic(analysis, f, links, encoding)));
  }
  return out;
}

std::vector<LspDiagnostic> syntax_diagnostics(const Document& document, const DocsLinks& links,
                                              Encoding encoding) {
  const SourceFile source{0, document.path(), document.text(), document.lines()};
  DiagnosticList found;
  syntax::syntax_diagnostics(document.tree(), source, found, &document.syntax_cache());
  std::vector<LspDiagnostic> out;
  for (const Diagnostic& d : found.all()) {
    out.push_back(
        finish(d.range.bytes, true, base_item(d, core_code_name(d.code), source, links, encoding)));
  }
  return out;
}

std::string publish_params(const std::string& uri, int version,
                           const std::vector<LspDiagnostic>& diagnostics, const LineIndex& lines,
                           std::string_view text, Encoding encoding) {
  std::string out = R"({"uri":)" + json(uri).dump(-1, ' ', false, json::error_handler_t::replace) +
                    R"(,"version":)" + std::to_string(version) + R"(,"diagnostics":[)";
  for (size_t i = 0; i < diagnostics.size(); ++i) {
    if (i > 0) out += ',';
    out += R"({"range":)";
    out += to_range(lines, text, diagnostics[i].bytes, encoding).dump();
    if (!diagnostics[i].body.empty()) out += ',' + diagnostics[i].body;
    out += '}';
  }
  return out + "]}";
}

void limit_diagnostics(std::vector<LspDiagnostic>& diagnostics, size_t max) {
  if (diagnostics.size() <= max) return;
  std::vector<size_t> order(diagnostics.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  const auto severity = [&](size_t i) { return diagnostics[i].item.value("severity", 1); };
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return severity(a) < severity(b); });
  std::vector<bool> kept(diagnostics.size(), false);
  for (size_t i = 0; i < max; ++i) kept[order[i]] = true;
  std::vector<LspDiagnostic> out;
  out.reserve(max + 1);
  std::optional<size_t> first_left_out;
  for (size_t i = 0; i < diagnostics.size(); ++i) {
    if (kept[i]) {
      out.push_back(std::move(diagnostics[i]));
    } else if (!first_left_out) {
      first_left_out = i;
    }
  }
  const size_t left_out = diagnostics.size() - max;
  json summary = {
      {"range", diagnostics[*first_left_out].item["range"]},
      {"severity", 3},
      {"source", "yagi"},
      {"message", std::to_string(left_out) + " more diagnostic" + (left_out == 1 ? "" : "s") +
                      " not shown (at most " + std::to_string(max) + " per document)"}};
  out.push_back(finish(diagnostics[*first_left_out].bytes, true, std::move(summary)));
  diagnostics = std::move(out);
}

json to_json(std::vector<LspDiagnostic>&& diagnostics) {
  json out = json::array();
  for (LspDiagnostic& d : diagnostics) out.push_back(std::move(d.item));
  return out;
}

json to_lsp_diagnostics(const Analysis& analysis, const DocsLinks& links, Encoding encoding) {
  return to_json(lsp_diagnostics(analysis, links, encoding));
}

std::optional<ByteRange> shift_through(ByteRange range, const ByteEdit& edit) {
  if (range.end < edit.begin || (range.end == edit.begin && range.begin < range.end)) {
    return range;  // wholly before the edit
  }
  if (range.begin >= edit.old_end && !(range.begin == edit.begin && range.end == edit.begin)) {
    const int64_t delta = int64_t(edit.new_end) - int64_t(edit.old_end);
    return ByteRange{static_cast<uint32_t>(range.begin + delta),
                     static_cast<uint32_t>(range.end + delta)};
  }
  return std::nullopt;
}

}  // namespace yagi::lsp
