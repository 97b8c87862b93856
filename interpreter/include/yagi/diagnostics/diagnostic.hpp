#pragma once

// The one diagnostic type every tool reports: the checker, the linter, the formatter's safety
// checks and the language server all produce and consume exactly this.

#include <optional>
#include <string>
#include <vector>

#include "yagi/source/source.hpp"

namespace yagi {

enum class Severity { kError, kWarning, kInfo, kHint };

/// "error", "warning", "info", "hint".
const char* severity_name(Severity severity);

struct TextEdit {
  SourceRange range;
  std::string new_text;
};

struct Fix {
  std::string title;
  std::vector<TextEdit> edits;
};

struct RelatedLocation {
  SourceRange range;
  std::string message;
};

struct Diagnostic {
  std::string code;  // stable, e.g. "E001"; documented in docs/diagnostics.md
  Severity severity = Severity::kError;
  SourceRange range;
  std::string message;
  std::vector<RelatedLocation> related;
  std::optional<Fix> fix;
};

/// Diagnostics in the order they were found.
class DiagnosticList {
 public:
  Diagnostic& add(std::string code, Severity severity, SourceRange range, std::string message);
  Diagnostic& error(std::string code, SourceRange range, std::string message) {
    return add(std::move(code), Severity::kError, range, std::move(message));
  }
  Diagnostic& warning(std::string code, SourceRange range, std::string message) {
    return add(std::move(code), Severity::kWarning, range, std::move(message));
  }
  void append(const DiagnosticList& other);

  bool has_errors() const;
  const std::vector<Diagnostic>& all() const { return items_; }
  std::vector<Diagnostic>& all() { return items_; }
  bool empty() const { return items_.empty(); }
  size_t size() const { return items_.size(); }

  /// Sorts by file, then start offset, then code (stable), so output is deterministic.
  void sort();

 private:
  std::vector<Diagnostic> items_;
};

}  // namespace yagi
