// Fuzz target `edits`: an initial text and a sequence of edits -> the language server's
// document store (Workspace, Document::apply_change).
//
// Input: the initial text up to the first NUL byte, then the edits, 6 bytes and an inserted
// text each (see apply_op). An input without a NUL (a plain source file, as in the seeds) is
// the initial text and 32 edits drawn from a generator seeded with its hash, inserting YAGI
// fragments.
//
// Invariants after every edit: the incremental tree equals a full parse of the new text, the
// text outside the reported byte edit is unchanged, and the analysis of every open document
// (the program through the overlay of the open buffers) keeps its diagnostics in bounds.

#include <cstdlib>
#include <random>
#include <string>

#include "document.hpp"
#include "support.hpp"
#include "targets.hpp"
#include "workspace.hpp"

namespace yagi::fuzz {
namespace {

const char* const kFragments[] = {
    "ä",
    "漢字",
    "😀",
    "\n",
    "\r\n",
    " ",
    "\t",
    "fluent f[String];",
    "fact g[{\"a\", \"b\"}];",
    "\"",
    "/*",
    "*/",
    "//",
    "<\"x\">",
    "if ",
    "then ",
    "else ",
    "end if",
    "{",
    "}",
    ";",
    "$",
    "(",
    ")",
    ",",
    "...",
    "action a($x)\nprecondition: true;\neffect: f += <$x>;\nend action\n",
    "proc p($y)\n  a($y);\nend proc\n",
    "while true do\n",
    "end while\n",
    "search\n",
    "end search\n",
    "pick <$x> from f such\n",
    "end pick\n",
    "foreach <$x> in f do\n",
    "end foreach\n",
    "exists <$x> in f such true",
    "@include \"lib.y\"\n",
    "exogenous-event e($x)\nend exogenous-event\n",
    "action s() external ($v)\n",
    "choose\n",
    "or\n",
    "end choose\n",
    "signal: \"go\";\n",
    "test ",
    "\xff",
    "\xe2\x82",
    ""};

struct Edit {
  std::optional<lsp::TextRange> range;
  std::string text;
  Encoding encoding = Encoding::kUtf16;
};

Encoding encoding_of(uint8_t bits) {
  switch (bits % 3) {
    case 0:
      return Encoding::kUtf16;
    case 1:
      return Encoding::kUtf8;
    default:
      return Encoding::kUtf32;
  }
}

/// A position: usually a valid one at a byte offset (mapped into `encoding`), sometimes raw
/// line and column numbers that may lie past the line or the text.
Position position_at(const lsp::Document& doc, bool raw, uint16_t value, Encoding encoding) {
  if (raw) return Position{static_cast<uint32_t>(value >> 8), static_cast<uint32_t>(value & 255)};
  const auto offset = static_cast<uint32_t>(value % (doc.text().size() + 1));
  return doc.lines().position(doc.text(), offset, encoding);
}

/// Six bytes: flags, start (2), end (2), text selector; then the inserted text.
///  flags bit 0-1: encoding; bit 2: raw positions; bit 3: text from the input (else a
///  fragment); bits 4-7 all set: replace the whole text.
Edit edit_from(ByteReader& in, const lsp::Document& doc) {
  const uint8_t flags = in.u8();
  const uint16_t start = in.u16();
  const uint16_t end = in.u16();
  const uint8_t selector = in.u8();
  Edit edit;
  edit.encoding = encoding_of(flags);
  if ((flags & 0xF0) != 0xF0) {
    const bool raw = (flags & 4) != 0;
    edit.range = lsp::TextRange{position_at(doc, raw, start, edit.encoding),
                                position_at(doc, raw, end, edit.encoding)};
  }
  if ((flags & 8) != 0) {
    edit.text = in.bytes(selector % 32);
  } else {
    edit.text = kFragments[selector % std::size(kFragments)];
  }
  return edit;
}

Edit random_edit(std::mt19937_64& rng, const lsp::Document& doc) {
  const auto size = static_cast<uint32_t>(doc.text().size());
  std::uniform_int_distribution<uint32_t> offset(0, size);
  uint32_t begin = offset(rng);
  uint32_t end = std::min(size, begin + static_cast<uint32_t>(rng() % 12));
  if (rng() % 3 == 0) end = begin;  // an insertion
  Edit edit;
  edit.encoding = encoding_of(static_cast<uint8_t>(rng()));
  edit.range = lsp::TextRange{doc.lines().position(doc.text(), begin, edit.encoding),
                              doc.lines().position(doc.text(), end, edit.encoding)};
  if (rng() % 4 != 0) edit.text = kFragments[rng() % std::size(kFragments)];
  return edit;
}

void apply(lsp::Workspace& workspace, lsp::Document& doc, const Edit& edit, int step) {
  const std::string before = doc.text();
  const auto byte_edit = doc.apply_change(edit.range, edit.text, edit.encoding);
  doc.set_version(doc.version() + 1);
  workspace.changed();
  const std::string& after = doc.text();
  const std::string where = "edit " + std::to_string(step) + ": ";
  if (byte_edit) {
    require(byte_edit->begin <= byte_edit->old_end && byte_edit->old_end <= before.size() &&
                byte_edit->new_end == byte_edit->begin + edit.text.size(),
            where + "the reported byte edit is inconsistent");
    require(
        after == before.substr(0, byte_edit->begin) + edit.text + before.substr(byte_edit->old_end),
        where + "the text is not the old text with the edit applied");
  } else {
    require(after == edit.text, where + "a whole-text change did not replace the text");
  }
  if (syntax::sexp(doc.tree().root()) != syntax::sexp(syntax::SyntaxTree::parse(after).root())) {
    std::string message = where + "the incremental tree differs from a full parse";
    if (byte_edit) {
      message += " after replacing bytes " + std::to_string(byte_edit->begin) + ".." +
                 std::to_string(byte_edit->old_end) + " with \"" + excerpt(edit.text) + "\"";
    }
    if (std::getenv("YAGI_FUZZ_VERBOSE") != nullptr) {
      message += "\nbefore: " + excerpt(before, 100000) + "\nafter: " + excerpt(after, 100000) +
                 "\nincremental: " + syntax::sexp(doc.tree().root()) +
                 "\nfull: " + syntax::sexp(syntax::SyntaxTree::parse(after).root());
    }
    throw Violation(message);
  }
}

void analyse_all(lsp::Workspace& workspace) {
  for (lsp::Document* doc : workspace.documents()) {
    const lsp::Analysis& analysis = workspace.analysis(*doc);
    const SourceFile& source = analysis.source();
    require(source.text == doc->text(), "the analysis did not read the open buffer");
    for (const Diagnostic& d : analysis.program.diagnostics.all()) {
      if (d.range.file != analysis.file) continue;
      require(d.range.bytes.begin <= d.range.bytes.end && d.range.bytes.end <= source.text.size(),
              "a diagnostic of the edited document lies outside it");
    }
  }
}

}  // namespace

void run_edits(const uint8_t* data, size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const size_t nul = input.find('\0');
  const std::string initial = input.substr(0, nul);

  lsp::Workspace workspace;
  // Two buffers, the second included by the first, so the overlay and includes take part.
  lsp::Document& doc = workspace.open("file:///fuzz/main.y", 1, initial);
  workspace.open("file:///fuzz/lib.y", 1, "fluent lib_f[String];\n");

  if (nul == std::string::npos) {
    std::mt19937_64 rng(hash_of(input));
    for (int step = 0; step < 32; ++step) apply(workspace, doc, random_edit(rng, doc), step);
  } else {
    ByteReader in(data + nul + 1, size - nul - 1);
    for (int step = 0; !in.empty() && step < 256; ++step) {
      apply(workspace, doc, edit_from(in, doc), step);
      if (step % 16 == 15) analyse_all(workspace);
    }
  }
  analyse_all(workspace);
}

}  // namespace yagi::fuzz
