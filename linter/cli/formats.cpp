#include "formats.hpp"

#include <filesystem>
#include <iomanip>
#include <map>
#include <nlohmann/json.hpp>

#include "yagi/diagnostics/codes.hpp"
#include "yagi/lint/registry.hpp"

namespace yagi::lint::cli {

namespace {

using nlohmann::json;

const char* fix_note(const Record& r) {
  if (!r.applicability) return "";
  return *r.applicability == Applicability::kSafe ? " (fixable)" : " (unsafe fix available)";
}

json position_json(const Where& start, const Where& end) {
  return {{"line", start.line},
          {"column", start.column},
          {"endLine", end.line},
          {"endColumn", end.column}};
}

json fix_json(const Record& r) {
  if (!r.fix_title) return nullptr;
  json edits = json::array();
  for (const EditRecord& e : r.edits) {
    json edit = position_json(e.start, e.end);
    edit["newText"] = e.new_text;
    edits.push_back(std::move(edit));
  }
  return {{"title", *r.fix_title},
          {"applicability", applicability_name(*r.applicability)},
          {"edits", std::move(edits)}};
}

std::string sarif_level(Severity severity) {
  switch (severity) {
    case Severity::kError:
      return "error";
    case Severity::kWarning:
      return "warning";
    default:
      return "note";
  }
}

/// A URI reference for a path: relative paths stay relative (resolved against %SRCROOT%);
/// characters outside the unreserved set and `/` are percent-encoded.
std::string uri_of(const std::string& path) {
  static const char* kHex = "0123456789ABCDEF";
  std::string out;
  for (unsigned char c : path) {
    if (std::isalnum(c) || c == '-' || c == '.' || c == '_' || c == '~' || c == '/') {
      out += static_cast<char>(c);
    } else {
      out += '%';
      out += kHex[c >> 4];
      out += kHex[c & 15];
    }
  }
  return out;
}

/// FNV-1a of the finding's code and its line's text without surrounding spaces, so the
/// fingerprint survives lines moving up or down.
std::string fingerprint(const Record& r) {
  std::string text = r.line_text;
  const size_t first = text.find_first_not_of(" \t");
  const size_t last = text.find_last_not_of(" \t\r");
  text = first == std::string::npos ? "" : text.substr(first, last - first + 1);
  uint64_t hash = 14695981039346656037ull;
  for (unsigned char c : r.code + ":" + text) {
    hash ^= c;
    hash *= 1099511628211ull;
  }
  std::ostringstream out;
  out << std::hex << std::setw(16) << std::setfill('0') << hash;
  return out.str();
}

json sarif_region(const Where& start, const Where& end) {
  return {{"startLine", start.line},
          {"startColumn", start.column16},
          {"endLine", end.line},
          {"endColumn", end.column16}};
}

/// Escapes for workflow commands: the message, and (more strictly) property values.
std::string github_escape(const std::string& text, bool property) {
  std::string out;
  for (char c : text) {
    if (c == '%') {
      out += "%25";
    } else if (c == '\r') {
      out += "%0D";
    } else if (c == '\n') {
      out += "%0A";
    } else if (property && c == ':') {
      out += "%3A";
    } else if (property && c == ',') {
      out += "%2C";
    } else {
      out += c;
    }
  }
  return out;
}

}  // namespace

void write_text(std::ostream& out, const std::vector<Record>& records) {
  size_t errors = 0;
  size_t warnings = 0;
  size_t infos = 0;
  size_t fixable = 0;
  size_t unsafe = 0;
  for (const Record& r : records) {
    out << r.display << ":" << r.start.line << ":" << r.start.column << ": "
        << severity_name(r.severity) << ": " << r.message << " [" << r.code << " " << r.rule << "]"
        << fix_note(r) << "\n";
    (r.severity == Severity::kError     ? errors
     : r.severity == Severity::kWarning ? warnings
                                        : infos)++;
    if (r.applicability) (*r.applicability == Applicability::kSafe ? fixable : unsafe)++;
  }
  if (records.empty()) {
    out << "All checks passed.\n";
    return;
  }
  out << "Found " << records.size() << (records.size() == 1 ? " finding" : " findings") << " ("
      << errors << " error" << (errors == 1 ? "" : "s") << ", " << warnings << " warning"
      << (warnings == 1 ? "" : "s") << ", " << infos << " info).";
  if (fixable != 0) out << " " << fixable << " fixable with --fix.";
  if (unsafe != 0) out << " " << unsafe << " more with --fix --unsafe-fixes.";
  out << "\n";
}

void write_json(std::ostream& out, const std::vector<Record>& records) {
  json array = json::array();
  for (const Record& r : records) {
    json object = {{"file", r.display},
                   {"line", r.start.line},
                   {"column", r.start.column},
                   {"endLine", r.end.line},
                   {"endColumn", r.end.column},
                   {"severity", severity_name(r.severity)},
                   {"code", r.code},
                   {"message", r.message},
                   {"rule", r.rule},
                   {"fix", fix_json(r)}};
    array.push_back(std::move(object));
  }
  out << array.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
}

void write_sarif(std::ostream& out, const std::vector<Record>& records) {
  json rules = json::array();
  std::map<std::string, size_t> index;
  auto add_rule = [&](std::string_view code, std::string_view name, std::string_view summary,
                      const std::string& level, const std::string& docs) {
    index[std::string(code)] = rules.size();
    rules.push_back({{"id", code},
                     {"name", name},
                     {"shortDescription", {{"text", summary}}},
                     {"help", {{"text", std::string(summary) + " (see " + docs + ")"}}},
                     {"defaultConfiguration", {{"level", level}}}});
  };
  for (const CodeInfo& info : all_codes()) {
    add_rule(info.code, info.name, info.summary, sarif_level(info.severity), "docs/diagnostics.md");
  }
  for (const Rule* rule : all_rules()) {
    const RuleInfo& info = rule->info();
    const std::string level =
        info.default_level == Level::kOff ? "none" : sarif_level(to_severity(info.default_level));
    add_rule(info.code, info.name, info.summary, level,
             "docs/rules/" + std::string(info.code) + ".md");
  }
  json results = json::array();
  for (const Record& r : records) {
    json location = {{"physicalLocation",
                      {{"artifactLocation", {{"uri", uri_of(r.display)}}},
                       {"region", sarif_region(r.start, r.end)}}}};
    if (r.display == r.path) {
      location["physicalLocation"]["artifactLocation"]["uri"] = "file://" + uri_of(r.path);
    } else {
      location["physicalLocation"]["artifactLocation"]["uriBaseId"] = "%SRCROOT%";
    }
    json result = {{"ruleId", r.code},
                   {"level", sarif_level(r.severity)},
                   {"message", {{"text", r.message}}},
                   {"locations", json::array({location})},
                   {"partialFingerprints", {{"primaryLocationLineHash", fingerprint(r)}}}};
    if (const auto it = index.find(r.code); it != index.end()) result["ruleIndex"] = it->second;
    if (r.fix_title) {
      json replacements = json::array();
      for (const EditRecord& e : r.edits) {
        replacements.push_back({{"deletedRegion", sarif_region(e.start, e.end)},
                                {"insertedContent", {{"text", e.new_text}}}});
      }
      result["fixes"] = json::array(
          {{{"description",
             {{"text", *r.fix_title + " (" + applicability_name(*r.applicability) + ")"}}},
            {"artifactChanges",
             json::array({{{"artifactLocation", location["physicalLocation"]["artifactLocation"]},
                           {"replacements", std::move(replacements)}}})}}});
    }
    results.push_back(std::move(result));
  }
  std::error_code ec;
  std::string root = std::filesystem::current_path(ec).string();
  if (root.empty() || root.back() != '/') root += "/";
  json sarif = {
      {"$schema", "https://json.schemastore.org/sarif-2.1.0.json"},
      {"version", "2.1.0"},
      {"runs",
       json::array({{{"tool",
                      {{"driver",
                        {{"name", "yagi-lint"},
                         {"semanticVersion", "0.1.0"},
                         {"rules", std::move(rules)}}}}},
                     {"columnKind", "utf16CodeUnits"},
                     {"originalUriBaseIds", {{"%SRCROOT%", {{"uri", "file://" + uri_of(root)}}}}},
                     {"results", std::move(results)}}})}};
  out << sarif.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
}

void write_github(std::ostream& out, const std::vector<Record>& records) {
  for (const Record& r : records) {
    const char* command = r.severity == Severity::kError     ? "error"
                          : r.severity == Severity::kWarning ? "warning"
                                                             : "notice";
    out << "::" << command << " file=" << github_escape(r.display, true) << ",line=" << r.start.line
        << ",col=" << r.start.column << ",endLine=" << r.end.line << ",endColumn=" << r.end.column
        << ",title=" << github_escape(r.code + " " + r.rule, true)
        << "::" << github_escape(r.message, false) << "\n";
  }
}

void write_statistics(std::ostream& out, const std::vector<Record>& records) {
  struct Count {
    size_t n = 0;
    size_t fixable = 0;
    std::string rule;
  };
  std::map<std::string, Count> counts;
  for (const Record& r : records) {
    Count& c = counts[r.code];
    ++c.n;
    c.rule = r.rule;
    if (r.applicability == Applicability::kSafe) ++c.fixable;
  }
  std::vector<std::pair<std::string, Count>> rows(counts.begin(), counts.end());
  std::stable_sort(rows.begin(), rows.end(),
                   [](const auto& a, const auto& b) { return a.second.n > b.second.n; });
  for (const auto& [code, c] : rows) {
    out << std::setw(6) << c.n << "  " << code << "  " << std::left << std::setw(30) << c.rule
        << std::right << (c.fixable != 0 ? "  [*] " + std::to_string(c.fixable) + " fixable" : "")
        << "\n";
  }
  out << std::setw(6) << records.size() << "  total\n";
}

void write_rule_list(std::ostream& out) {
  for (const Rule* rule : all_rules()) {
    const RuleInfo& info = rule->info();
    out << info.code << "  " << std::left << std::setw(30) << info.name << std::setw(8)
        << level_name(info.default_level) << std::setw(12)
        << (info.fixes.empty() ? "-" : std::string(info.fixes)) << std::right << info.summary
        << "\n";
  }
}

}  // namespace yagi::lint::cli
