#include "verify.hpp"

#include <algorithm>

#include "yagi/ast/equal.hpp"
#include "yagi/syntax/lower.hpp"
#include "yagi/syntax/syntax_diagnostics.hpp"

namespace yagi::format {

namespace {

std::string where(std::string_view text, const SourceRange& range) {
  const LineIndex lines(text);
  const Position p = lines.position(text, range.bytes.begin, Encoding::kUtf8);
  return std::to_string(p.line + 1) + ":" + std::to_string(p.column + 1);
}

Diagnostic refusal(FileId file, uint32_t offset, std::string reason) {
  Diagnostic d;
  d.code = kRefusedCode;
  d.severity = Severity::kError;
  d.range = {file, {offset, offset}};
  d.message =
      "yagi-fmt refused to format this file, which is left unchanged: " + std::move(reason) +
      ". This is a bug in yagi-fmt; please report it with the file.";
  return d;
}

std::vector<std::string> codes(const DiagnosticList& list) {
  std::vector<std::string> out;
  for (const Diagnostic& d : list.all()) out.push_back(d.code);
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

Snapshot take_snapshot(const syntax::SyntaxTree& tree, const CommentTable& comments, FileId file) {
  Snapshot out;
  SourceFile source{file, "", tree.text(), LineIndex(tree.text())};
  syntax::syntax_diagnostics(tree, source, out.syntax);
  syntax::NodeIdAllocator ids;
  DiagnosticList lowering;
  out.ast = syntax::lower(tree, file, ids, lowering);
  ast::trim_doc_comment_lines(out.ast);
  // Lowering reports E060 (bad `...` range, the linter's business) and E001 only for nesting
  // beyond its limit.
  for (const Diagnostic& d : lowering.all()) {
    out.too_deep = out.too_deep || d.code == "E001";
  }
  out.comments.reserve(comments.size());
  for (const Comment& c : comments.all()) {
    out.comments.emplace_back(printed_comment(tree.text(), c));
  }
  std::sort(out.comments.begin(), out.comments.end());
  return out;
}

std::optional<Diagnostic> check_output(const Snapshot& before, std::string_view before_text,
                                       const std::string& after, bool tolerate_errors,
                                       FileId file) {
  const syntax::SyntaxTree tree = syntax::SyntaxTree::parse(after);
  const Snapshot now = take_snapshot(tree, CommentTable(tree), file);
  if (!tolerate_errors && !now.syntax.empty()) {
    const Diagnostic& first = now.syntax.all().front();
    return refusal(file, 0,
                   "its output has a syntax error at " + where(after, first.range) + " (" +
                       first.message + ")");
  }
  if (tolerate_errors && codes(now.syntax) != codes(before.syntax)) {
    return refusal(file, 0,
                   "its output has other syntax errors than the input (" +
                       std::to_string(now.syntax.size()) + " instead of " +
                       std::to_string(before.syntax.size()) + ")");
  }
  if (const auto mismatch = ast::first_difference(before.ast, now.ast)) {
    const uint32_t at = mismatch->left.valid() ? mismatch->left.bytes.begin : 0;
    std::string reason = "its output means a different program (" + mismatch->what + " differs";
    if (mismatch->left.valid()) reason += " at " + where(before_text, mismatch->left);
    if (mismatch->right.valid())
      reason += ", at " + where(after, mismatch->right) + " of the output";
    return refusal(file, at, reason + ")");
  }
  if (now.comments != before.comments) {
    std::vector<std::string> lost;
    std::set_difference(before.comments.begin(), before.comments.end(), now.comments.begin(),
                        now.comments.end(), std::back_inserter(lost));
    std::vector<std::string> added;
    std::set_difference(now.comments.begin(), now.comments.end(), before.comments.begin(),
                        before.comments.end(), std::back_inserter(added));
    std::string reason = "its output does not have the same comments";
    if (!lost.empty()) reason += "; lost: " + lost.front();
    if (!added.empty()) reason += "; new: " + added.front();
    return refusal(file, 0, reason);
  }
  return std::nullopt;
}

}  // namespace yagi::format
