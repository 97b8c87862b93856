#include "yagi/syntax/incomplete_input.hpp"

#include <string>

#include "yagi/diagnostics/codes.hpp"
#include "yagi/diagnostics/diagnostic.hpp"
#include "yagi/source/source.hpp"
#include "yagi/syntax/syntax_diagnostics.hpp"
#include "yagi/syntax/syntax_tree.hpp"

namespace yagi::syntax {

namespace {

/// The offset just after the last byte of `text` that is neither whitespace nor a comment.
size_t end_of_content(std::string_view text) {
  size_t end = 0;
  size_t at = 0;
  while (at < text.size()) {
    const char c = text[at];
    if (c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f') {
      ++at;
    } else if (text.substr(at, 2) == "//") {
      const size_t newline = text.find('\n', at);
      at = newline == std::string_view::npos ? text.size() : newline;
    } else if (text.substr(at, 2) == "/*") {
      const size_t close = text.find("*/", at + 2);
      at = close == std::string_view::npos ? text.size() : close + 2;
    } else if (c == '"') {
      const size_t close = text.find('"', at + 1);
      at = close == std::string_view::npos ? text.size() : close + 1;
      end = at;
    } else {
      end = ++at;
    }
  }
  return end;
}

bool is_code(const Diagnostic& d, Code code) { return d.code == code_info(code).code; }

}  // namespace

bool is_incomplete_input(std::string_view text) {
  SourceManager sources;
  const FileId id = sources.add("<input>", std::string(text));
  const SyntaxTree tree = SyntaxTree::parse(std::string(text));
  DiagnosticList diagnostics;
  syntax_diagnostics(tree, sources.file(id), diagnostics);
  const size_t content_end = end_of_content(text);
  for (const Diagnostic& d : diagnostics.all()) {
    // Unclosed constructs, strings and comments: whatever follows may close them.
    if (is_code(d, Code::kUnclosedConstruct) || is_code(d, Code::kUnterminatedString) ||
        is_code(d, Code::kUnterminatedComment)) {
      return true;
    }
    // A missing token (`;`, `)`, ...) after the last word: it may be on the next line.
    if (is_code(d, Code::kMissingToken) && d.range.bytes.begin >= content_end) return true;
    // "unexpected end of file: `proc` at 1:1 is incomplete"
    if (is_code(d, Code::kSyntaxError) && d.message.starts_with("unexpected end of file")) {
      return true;
    }
  }
  return false;
}

}  // namespace yagi::syntax
