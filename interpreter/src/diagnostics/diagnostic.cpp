#include "yagi/diagnostics/diagnostic.hpp"

#include <algorithm>
#include <tuple>

namespace yagi {

const char* severity_name(Severity severity) {
  switch (severity) {
    case Severity::kError:
      return "error";
    case Severity::kWarning:
      return "warning";
    case Severity::kInfo:
      return "info";
    case Severity::kHint:
      return "hint";
  }
  return "error";
}

Diagnostic& DiagnosticList::add(std::string code, Severity severity, SourceRange range,
                                std::string message) {
  Diagnostic& d = items_.emplace_back();
  d.code = std::move(code);
  d.severity = severity;
  d.range = range;
  d.message = std::move(message);
  return d;
}

void DiagnosticList::append(const DiagnosticList& other) {
  items_.insert(items_.end(), other.items_.begin(), other.items_.end());
}

bool DiagnosticList::has_errors() const {
  return std::any_of(items_.begin(), items_.end(),
                     [](const Diagnostic& d) { return d.severity == Severity::kError; });
}

void DiagnosticList::sort() {
  std::stable_sort(items_.begin(), items_.end(), [](const Diagnostic& a, const Diagnostic& b) {
    return std::tie(a.range.file, a.range.bytes.begin, a.code) <
           std::tie(b.range.file, b.range.bytes.begin, b.code);
  });
}

}  // namespace yagi
