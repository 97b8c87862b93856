#include "yagi/diagnostics/codes.hpp"

#include <array>

namespace yagi {

namespace {

constexpr std::array kCodes = {
#define YAGI_CODE_INFO(constant, code, name, severity, summary) \
  CodeInfo{Code::constant, code, name, Severity::severity, summary},
    YAGI_CORE_DIAGNOSTICS(YAGI_CODE_INFO)
#undef YAGI_CODE_INFO
};

}  // namespace

const CodeInfo& code_info(Code code) { return kCodes.at(static_cast<size_t>(code)); }

std::span<const CodeInfo> all_codes() { return kCodes; }

bool is_syntax_code(std::string_view code) {
  for (const Code c : {Code::kSyntaxError, Code::kMissingToken, Code::kUnclosedConstruct,
                       Code::kUnterminatedString, Code::kUnterminatedComment}) {
    if (code_info(c).code == code) return true;
  }
  return false;
}

Diagnostic& report(DiagnosticList& list, Code code, SourceRange range, std::string message) {
  const CodeInfo& info = code_info(code);
  return list.add(std::string(info.code), info.severity, range, std::move(message));
}

}  // namespace yagi
