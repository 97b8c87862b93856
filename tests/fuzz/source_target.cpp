// Fuzz target `source`: source text -> parse, lower, check, lint (and lint fixes), format.
//
// Invariants beyond "does not crash":
//  - every diagnostic points into the file it names;
//  - a tree with an ERROR or MISSING node has at least one syntax diagnostic;
//  - a text without syntax errors is formatted (never refused, unless it nests more than the
//    formatter's depth limit), its formatting means the same program (equal ASTs, doc
//    comments compared without trailing whitespace), formatting it again changes nothing, and
//    the edits of the result turn the input into the output;
//  - range formatting of a clean text yields a text that formats like the whole;
//  - the lint fixes of a clean text leave it without syntax errors.

#include <string>

#include "comparable_ast.hpp"
#include "support.hpp"
#include "targets.hpp"
#include "yagi/ast/equal.hpp"
#include "yagi/format/format.hpp"
#include "yagi/frontend/program.hpp"
#include "yagi/lint/fixes.hpp"
#include "yagi/lint/lint.hpp"
#include "yagi/sema/model.hpp"
#include "yagi/syntax/syntax_diagnostics.hpp"
#include "yagi/syntax/syntax_tree.hpp"

namespace yagi::fuzz {
namespace {

DiagnosticList syntax_errors_of(const syntax::SyntaxTree& tree) {
  SourceFile source{0, kRootPath, tree.text(), LineIndex(tree.text())};
  DiagnosticList diagnostics;
  syntax::syntax_diagnostics(tree, source, diagnostics);
  return diagnostics;
}

DiagnosticList syntax_errors_of(const std::string& text) {
  return syntax_errors_of(syntax::SyntaxTree::parse(text));
}

void require_in_bounds(const frontend::Program& program, const Diagnostic& d) {
  const std::string where = "diagnostic " + d.code + " (" + d.message + ")";
  if (!d.range.valid()) return;  // program-wide diagnostics name no file
  require(d.range.file < program.sources.size(), where + " names an unknown file");
  const SourceFile& file = program.sources.file(d.range.file);
  require(d.range.bytes.begin <= d.range.bytes.end && d.range.bytes.end <= file.text.size(),
          where + " has a range outside its file");
  for (const RelatedLocation& related : d.related) {
    if (!related.range.valid()) continue;
    require(related.range.file < program.sources.size() &&
                related.range.bytes.begin <= related.range.bytes.end &&
                related.range.bytes.end <= program.sources.file(related.range.file).text.size(),
            where + " has a related location outside its file");
  }
}

std::string first_message(const format::FormatResult& result) {
  return result.diagnostics.empty() ? std::string("(no diagnostic)")
                                    : result.diagnostics.all().front().message;
}

bool too_deep(const format::FormatResult& result) {
  return result.status == format::Status::kRefused &&
         first_message(result).find("levels deep") != std::string::npos;
}

void check_formatting(const std::string& text, const syntax::SyntaxTree& tree, uint64_t seed) {
  format::FormatOptions options;
  options.indent = 1 + static_cast<uint32_t>(seed % 4);
  options.line_width = 20 + static_cast<uint32_t>((seed >> 8) % 100);
  const format::FormatResult result = format::format_document(tree, options);
  if (too_deep(result)) return;
  require(result.status == format::Status::kFormatted,
          "a text without syntax errors was not formatted: " + first_message(result));
  require(lint::apply_edits(text,
                            [&] {
                              std::vector<TextEdit> edits;
                              for (const format::Edit& e : result.edits)
                                edits.push_back({{0, e.range}, e.new_text});
                              return edits;
                            }()) == result.text,
          "the formatter's edits do not turn the input into its output");
  require(syntax_errors_of(result.text).empty(), "the formatted text has syntax errors");
  const auto difference = ast::first_difference(test_common::comparable_ast(text),
                                                test_common::comparable_ast(result.text));
  require(!difference, "formatting changed the program: " + (difference ? difference->what : ""));
  const format::FormatResult again = format::format_text(result.text, options);
  require(again.status == format::Status::kFormatted,
          "the formatted text was not formatted again: " + first_message(again));
  require(again.text == result.text, "formatting is not idempotent");

  // A range: the lines from the input's hash; the result must parse and format like the whole.
  uint32_t lines = 1;
  for (const char c : text) lines += c == '\n' ? 1u : 0u;
  const uint32_t first = 1 + static_cast<uint32_t>((seed >> 16) % lines);
  const uint32_t last = first + static_cast<uint32_t>((seed >> 24) % (lines - first + 1));
  const format::FormatResult range = format::format_range(tree, {first, last}, options);
  if (too_deep(range)) return;
  require(range.status == format::Status::kFormatted,
          "range formatting refused a text without syntax errors: " + first_message(range));
  const format::FormatResult whole = format::format_text(range.text, options);
  require(whole.status == format::Status::kFormatted && whole.text == result.text,
          "a range-formatted text does not format like the whole text");
}

}  // namespace

void run_source(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const uint64_t seed = hash_of(text);

  MemoryLoader loader;
  loader.set(kRootPath, text);
  frontend::Program program = frontend::load_program(kRootPath, loader);
  require(program.loaded, "the root file was not loaded: " + program.load_error);
  require(!program.trees.empty() && program.trees.front() != nullptr, "no syntax tree kept");
  DiagnosticList diagnostics = program.diagnostics;
  const sema::SemanticModel model = sema::analyze(program, diagnostics);
  const lint::LintConfig config;
  const lint::LintResult linted = lint::lint(program, model, diagnostics, config);
  for (const Diagnostic& d : diagnostics.all()) require_in_bounds(program, d);
  for (const lint::Finding& finding : linted.findings) {
    require_in_bounds(program, finding.diagnostic);
  }

  const syntax::SyntaxTree& tree = *program.trees.front();
  const bool clean = syntax_errors_of(tree).empty();  // the program's tree: parsed once
  // (Not the converse: empty blocks and bad escapes are syntax errors in a tree without one.)
  require(!clean || !tree.has_errors(), "the tree has an error, but no syntax diagnostic says so");
  if (clean) {
    check_formatting(text, tree, seed);
    const lint::FixResult fixed = lint::fix_program(kRootPath, loader, config, true, 3);
    const auto it = fixed.fixed.find(kRootPath);
    if (it != fixed.fixed.end()) {
      require(syntax_errors_of(it->second).empty(), "the lint fixes introduced a syntax error");
    }
  } else {
    format::FormatOptions options;
    require(format::format_document(tree, options).status == format::Status::kSyntaxErrors,
            "a text with syntax errors was formatted without tolerate_errors");
    options.tolerate_errors = true;
    const format::FormatResult tolerated = format::format_document(tree, options);
    if (tolerated.ok()) {
      require(!syntax_errors_of(tolerated.text).empty(),
              "tolerant formatting removed every syntax error");
    }
  }
}

}  // namespace yagi::fuzz
