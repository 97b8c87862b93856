#include "suppressions.hpp"

#include <limits>
#include <map>

#include "util.hpp"
#include "yagi/diagnostics/codes.hpp"
#include "yagi/lint/registry.hpp"

namespace yagi::lint {

namespace {

constexpr std::string_view kMarker = "yagi-lint:";

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) {
    s.remove_suffix(1);
  }
  return s;
}

/// The comment's text after `//` or inside `/* */`, if it is a yagi-lint directive.
std::optional<std::string_view> directive_text(std::string_view comment) {
  if (comment.substr(0, 2) == "//") {
    comment.remove_prefix(2);
  } else if (comment.substr(0, 2) == "/*") {
    comment.remove_prefix(2);
    if (comment.size() >= 2 && comment.substr(comment.size() - 2) == "*/") {
      comment.remove_suffix(2);
    }
  } else {
    return std::nullopt;
  }
  comment = trim(comment);
  if (comment.substr(0, kMarker.size()) != kMarker) return std::nullopt;
  return trim(comment.substr(kMarker.size()));
}

/// Resolves a code or name written in a directive: a lint rule's code, or W001. Empty with
/// `error` set when it cannot be suppressed.
std::string resolve(std::string_view written, std::string& error) {
  if (const Rule* rule = find_rule(written)) return std::string(rule->info().code);
  for (const CodeInfo& info : all_codes()) {
    if (info.code != written && info.name != written) continue;
    if (info.severity == Severity::kError) {
      error = quoted(written) +
              " is an error of the core (`yagi check`); errors cannot be "
              "suppressed, only fixed";
      return "";
    }
    return std::string(info.code);
  }
  error = quoted(written) + " is not a rule code or name; `yagi-lint --list-rules` lists them";
  return "";
}

std::string code_label(const std::string& code) {
  if (const Rule* rule = find_rule(code)) {
    return std::string(rule->info().code) + " (" + std::string(rule->info().name) + ")";
  }
  return code;
}

}  // namespace

Suppressions::Suppressions(const frontend::Program& program, std::vector<Finding>& invalid)
    : program_(program) {
  for (FileId file = 0; file < program.sources.size(); ++file) parse(program, file, invalid);
}

void Suppressions::parse(const frontend::Program& program, FileId file,
                         std::vector<Finding>& invalid) {
  if (file >= program.trees.size() || !program.trees[file]) return;
  const syntax::SyntaxTree& tree = *program.trees[file];
  const std::string& text = tree.text();
  const SourceFile& source = program.sources.file(file);
  auto invalid_at = [&](SourceRange range, std::string message) {
    Finding& f = invalid.emplace_back();
    f.diagnostic.code = std::string(kInvalidSuppression);
    f.diagnostic.range = range;
    f.diagnostic.message = std::move(message);
  };
  // Only comments can hold directives; find the marker in the text, then ask the tree
  // whether it stands in a comment (and not in a string), instead of walking every node.
  std::map<std::string, std::pair<size_t, size_t>> open;  // code -> (directive, entry)
  uint32_t previous_comment = std::numeric_limits<uint32_t>::max();
  for (size_t at = text.find(kMarker); at != std::string::npos; at = text.find(kMarker, at + 1)) {
    const uint32_t offset = static_cast<uint32_t>(at);
    TSNode node = ts_node_descendant_for_byte_range(tree.root(), offset, offset + 1);
    if (std::string_view(ts_node_type(node)) != "comment") continue;
    const uint32_t begin = ts_node_start_byte(node);
    const uint32_t end = ts_node_end_byte(node);
    if (begin == previous_comment) continue;  // a second marker in the same comment
    previous_comment = begin;
    const auto body = directive_text(std::string_view(text).substr(begin, end - begin));
    if (!body) continue;
    const SourceRange range{file, {begin, end}};
    std::string_view rest = *body;
    const size_t reason = rest.find("--");
    if (reason != std::string_view::npos) rest = trim(rest.substr(0, reason));
    const size_t space = rest.find_first_of(" \t");
    const std::string_view word = rest.substr(0, space);
    rest = space == std::string_view::npos ? std::string_view() : trim(rest.substr(space));
    const uint32_t line = source.position(begin, Encoding::kUtf8).line;
    Directive d{Kind::kLine, range, {}};
    uint32_t first = line;
    uint32_t last = line;
    bool enable = false;
    if (word == "disable-next-line") {
      d.kind = Kind::kNextLine;
      first = last = line + 1;
    } else if (word == "disable-line") {
      d.kind = Kind::kLine;
    } else if (word == "disable") {
      d.kind = Kind::kRange;
      last = std::numeric_limits<uint32_t>::max();
    } else if (word == "disable-file") {
      d.kind = Kind::kFile;
      first = 0;
      last = std::numeric_limits<uint32_t>::max();
    } else if (word == "enable") {
      enable = true;
    } else {
      invalid_at(range, "unknown yagi-lint directive " + quoted(word) +
                            "; use disable-next-line, disable-line, disable, enable or "
                            "disable-file");
      continue;
    }
    // Codes: separated by spaces or commas.
    std::vector<std::string> written;
    std::string current;
    for (char c : std::string(rest) + " ") {
      if (c == ' ' || c == ',' || c == '\t') {
        if (!current.empty()) written.push_back(current);
        current.clear();
      } else {
        current += c;
      }
    }
    bool bad = false;
    for (const std::string& w : written) {
      std::string error;
      std::string code = resolve(w, error);
      if (code.empty()) {
        invalid_at(range, error);
        bad = true;
        continue;
      }
      d.entries.push_back({code, first, last, false});
    }
    if (enable) {
      // Closes the named ranges (every open one without codes); an `enable` with nothing
      // open is harmless and left alone.
      for (auto it = open.begin(); it != open.end();) {
        bool closes = written.empty();
        for (const Entry& e : d.entries) closes = closes || e.code == it->first;
        if (closes) {
          directives_[it->second.first].entries[it->second.second].last_line = line;
          it = open.erase(it);
        } else {
          ++it;
        }
      }
      continue;
    }
    if (written.empty()) d.entries.push_back({"", first, last, false});
    if (d.entries.empty()) {
      if (!bad) invalid_at(range, "this directive names no rule");
      continue;
    }
    directives_.push_back(std::move(d));
    if (directives_.back().kind == Kind::kRange) {
      for (size_t i = 0; i < directives_.back().entries.size(); ++i) {
        open[directives_.back().entries[i].code] = {directives_.size() - 1, i};
      }
    }
  }
}

bool Suppressions::suppresses(const Finding& finding) {
  if (finding.core && finding.diagnostic.severity == Severity::kError) return false;
  const SourceRange& range = finding.diagnostic.range;
  if (!range.valid()) return false;
  const uint32_t line =
      program_.sources.file(range.file).position(range.bytes.begin, Encoding::kUtf8).line;
  bool suppressed = false;
  for (Directive& d : directives_) {
    if (d.comment.file != range.file) continue;
    for (Entry& e : d.entries) {
      if (line < e.first_line || line > e.last_line) continue;
      if (e.code.empty() || e.code == finding.diagnostic.code) {
        e.used = true;
        suppressed = true;
      }
    }
  }
  return suppressed;
}

void Suppressions::report_unused(std::vector<Finding>& out) const {
  for (const Directive& d : directives_) {
    // A suppression in an included file may serve another program that includes it; it is
    // checked when that file is linted as a program of its own.
    if (d.comment.file != 0) continue;
    std::vector<const Entry*> unused;
    for (const Entry& e : d.entries) {
      if (!e.used) unused.push_back(&e);
    }
    if (unused.empty()) continue;
    std::string what;
    for (const Entry* e : unused) {
      what += (what.empty() ? "" : ", ") + (e->code.empty() ? "any rule" : code_label(e->code));
    }
    Finding& f = out.emplace_back();
    f.diagnostic.code = std::string(kUnusedSuppression);
    f.diagnostic.range = d.comment;
    f.diagnostic.message =
        "unused suppression: no " + what + " finding is reported where " + "this comment applies";
    if (unused.size() == d.entries.size()) {
      f.diagnostic.fix =
          Fix{"remove the suppression comment", {{deletion_range(program_, d.comment), ""}}};
      f.applicability = Applicability::kSafe;
    }
  }
}

}  // namespace yagi::lint
