// Whole-document formatting and the pipeline steps it shares with range formatting.

#include <algorithm>

#include "pipeline.hpp"
#include "printer.hpp"

namespace yagi::format {

namespace {

/// The line break the text uses: CRLF if its first line ends in one.
std::string newline_of(std::string_view text) {
  const size_t lf = text.find('\n');
  return lf != std::string_view::npos && lf > 0 && text[lf - 1] == '\r' ? "\r\n" : "\n";
}

void refuse(FormatResult& result, FileId file, std::string message) {
  result.status = Status::kRefused;
  result.diagnostics.error(
      kRefusedCode, {file, {0, 0}},
      "yagi-fmt refused to format this file, which is left unchanged: " + std::move(message));
}

}  // namespace

std::optional<Prepared> prepare(const syntax::SyntaxTree& tree, const FormatOptions& options,
                                FormatResult& result) {
  result = FormatResult{};
  result.text = tree.text();
  Prepared input{&tree, options, CommentTable(tree), {}};
  input.before = take_snapshot(tree, input.comments, options.file);
  if (!input.before.syntax.empty()) {
    result.diagnostics = input.before.syntax;
    if (!options.tolerate_errors) {
      result.status = Status::kSyntaxErrors;
      return std::nullopt;
    }
  }
  if (input.before.too_deep) {
    refuse(result, options.file,
           "it nests formulas, sets or statements more than 1000 levels deep");
    return std::nullopt;
  }
  return input;
}

std::optional<Printed> print(const Prepared& input, bool record_spans, FormatResult& result) {
  Writer writer(input.tree->text(), input.comments, newline_of(input.tree->text()), record_spans);
  std::vector<ByteRange> errors;
  for (const Diagnostic& d : input.before.syntax.all()) {
    errors.push_back(d.range.bytes);
  }
  Printer printer(*input.tree, input.comments, writer, input.options, std::move(errors));
  try {
    printer.program();
  } catch (const NestingTooDeep&) {
    refuse(result, input.options.file,
           "it nests more than " + std::to_string(Printer::kMaxDepth) + " levels deep");
    return std::nullopt;
  }
  Printed out;
  out.spans = writer.spans();
  out.text = writer.take();
  return out;
}

void accept(const Prepared& input, std::string text, FormatResult& result) {
  if (auto problem = check_output(input.before, input.tree->text(), text,
                                  input.options.tolerate_errors, input.options.file)) {
    result.status = Status::kRefused;
    result.diagnostics.all().push_back(std::move(*problem));
    return;
  }
  result.status = Status::kFormatted;
  result.edits = minimal_edits(input.tree->text(), text);
  result.text = std::move(text);
}

std::vector<Edit> minimal_edits(std::string_view before, std::string_view after) {
  if (before == after) {
    return {};
  }
  size_t prefix = 0;
  const size_t shorter = std::min(before.size(), after.size());
  while (prefix < shorter && before[prefix] == after[prefix]) {
    ++prefix;
  }
  size_t suffix = 0;
  while (suffix < shorter - prefix &&
         before[before.size() - 1 - suffix] == after[after.size() - 1 - suffix]) {
    ++suffix;
  }
  Edit edit;
  edit.range = {static_cast<uint32_t>(prefix), static_cast<uint32_t>(before.size() - suffix)};
  edit.new_text = std::string(after.substr(prefix, after.size() - suffix - prefix));
  return {std::move(edit)};
}

FormatResult format_document(const syntax::SyntaxTree& tree, const FormatOptions& options) {
  FormatResult result;
  const std::optional<Prepared> input = prepare(tree, options, result);
  if (!input) {
    return result;
  }
  std::optional<Printed> printed = print(*input, false, result);
  if (printed) {
    accept(*input, std::move(printed->text), result);
  }
  return result;
}

FormatResult format_text(std::string text, const FormatOptions& options) {
  const syntax::SyntaxTree tree = syntax::SyntaxTree::parse(std::move(text));
  return format_document(tree, options);
}

}  // namespace yagi::format
