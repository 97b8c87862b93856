#include "code_actions.hpp"

#include <algorithm>
#include <set>

#include "ast_walk.hpp"
#include "lookup.hpp"
#include "yagi/diagnostics/codes.hpp"
#include "yagi/frontend/overlay_loader.hpp"
#include "yagi/lint/fixes.hpp"

namespace yagi::lsp {
namespace {

bool touches(ByteRange a, ByteRange b) { return a.begin <= b.end && b.begin <= a.end; }

class Builder {
 public:
  Builder(const Analysis& analysis, const Document& document, const DocsLinks& links,
          Encoding encoding)
      : analysis_(analysis), document_(document), links_(links), encoding_(encoding) {}

  json edit(ByteRange range, const std::string& text) const {
    return {{"range", to_range(analysis_.source(), range, encoding_)}, {"newText", text}};
  }

  /// A WorkspaceEdit of this document, with its version.
  json workspace_edit(json edits) const {
    return {{"documentChanges",
             json::array(
                 {{{"textDocument", {{"uri", document_.uri()}, {"version", document_.version()}}},
                   {"edits", std::move(edits)}}})}};
  }

  json action(const std::string& title, std::string_view kind, json diagnostics, json edits,
              bool preferred) const {
    json out{{"title", title},
             {"kind", kind},
             {"diagnostics", std::move(diagnostics)},
             {"edit", workspace_edit(std::move(edits))}};
    if (preferred) out["isPreferred"] = true;
    return out;
  }

  json diagnostic(const lint::Finding& finding) const {
    return to_lsp_diagnostic(analysis_, finding, links_, encoding_);
  }

  const Analysis& analysis() const { return analysis_; }
  const std::string& text() const { return analysis_.source().text; }

 private:
  const Analysis& analysis_;
  const Document& document_;
  const DocsLinks& links_;
  Encoding encoding_;
};

// ------------------------------------------------------------------ placing a declaration

bool is_declaration(const ast::Item& item) {
  return !std::holds_alternative<ast::Statement>(item.node);
}

bool is_callable(const ast::Item& item) {
  return std::holds_alternative<ast::ActionDecl>(item.node) ||
         std::holds_alternative<ast::ProcDecl>(item.node) ||
         std::holds_alternative<ast::EventDecl>(item.node);
}

bool spans_lines(const std::string& text, const ast::Item& item) {
  const ByteRange r = item_range(item).bytes;
  return text.find('\n', r.begin) < r.end;
}

size_t line_start(const std::string& text, size_t at) {
  const size_t lf = at == 0 ? std::string::npos : text.rfind('\n', at - 1);
  return lf == std::string::npos ? 0 : lf + 1;
}

/// Where a new top-level declaration goes, and the text to insert there.
/// The place: after the last declaration of the same sort (relations, or callables) before
/// the first top-level item that uses the name, else after the last declaration of any sort
/// (or include) before it, else right before that item (above its doc comment). Declaring
/// before the first use keeps top-level order right (E026); next to its kind keeps the
/// declarations together.
json insert_declaration(const Builder& b, size_t first_use, const std::string& declaration,
                        bool relation) {
  const std::vector<ast::Item>& items = b.analysis().program.files[b.analysis().file].items;
  const std::string& text = b.text();
  const bool multi_line = declaration.find('\n') != std::string::npos;
  const size_t first_lf = text.find('\n');
  const std::string nl =
      first_lf != std::string::npos && first_lf > 0 && text[first_lf - 1] == '\r' ? "\r\n" : "\n";
  std::string decl = declaration;
  if (nl != "\n") {
    for (size_t at = decl.find('\n'); at != std::string::npos; at = decl.find('\n', at + 2)) {
      decl.replace(at, 1, nl);
    }
  }
  std::optional<size_t> after;
  for (size_t i = 0; i < first_use && i < items.size(); ++i) {
    const bool same_sort =
        relation ? std::holds_alternative<ast::RelationDecl>(items[i].node) : is_callable(items[i]);
    if (same_sort) after = i;
  }
  if (!after) {
    for (size_t i = 0; i < first_use && i < items.size(); ++i) {
      if (is_declaration(items[i])) after = i;
    }
  }
  if (after) {
    const uint32_t end = item_range(items[*after]).bytes.end;
    size_t lf = std::min(text.find('\n', end), text.size());
    if (lf > end && text[lf - 1] == '\r') --lf;
    const bool blank = multi_line || spans_lines(text, items[*after]);
    const uint32_t at = static_cast<uint32_t>(lf);
    return b.edit({at, at}, (blank ? nl + nl : nl) + decl);
  }
  size_t at = first_use < items.size() ? line_start(text, item_range(items[first_use]).bytes.begin)
                                       : text.size();
  // Above the item's doc comment: consecutive `//` lines directly above it.
  while (at > 0) {
    const size_t above = line_start(text, at - 1);
    const std::string_view line(text.data() + above, at - above);
    const size_t first = line.find_first_not_of(" \t");
    if (first == std::string_view::npos || line.substr(first, 2) != "//") break;
    at = above;
  }
  const uint32_t offset = static_cast<uint32_t>(at);
  return b.edit({offset, offset}, decl + (multi_line ? nl + nl : nl));
}

// ------------------------------------------------------------------ declare a relation

/// The uses of an undeclared relation in one file: where it is first used, and the tuples
/// that tell its arity and the values of its columns.
class RelationUses : public AstVisitor {
 public:
  explicit RelationUses(std::string name) : name_(std::move(name)) {}

  std::optional<size_t> first_item;
  std::vector<const ast::Tuple*> tuples;

  void item(const ast::Item&, size_t index) override { current_ = index; }

  void statement(const ast::Statement& s) override {
    using Kind = ast::Statement::Kind;
    if ((s.kind == Kind::kFluentAssign || s.kind == Kind::kQuery) && s.name.text == name_) {
      used();
      if (s.set_value) literal_tuples(*s.set_value);
    }
    if ((s.kind == Kind::kForeach || s.kind == Kind::kPick) && names_this(s.source.get())) {
      tuples.push_back(&s.pattern);
    }
  }

  void formula(const ast::Formula& f) override {
    using Kind = ast::Formula::Kind;
    if ((f.kind == Kind::kMembership || f.kind == Kind::kExists || f.kind == Kind::kAll) &&
        names_this(f.source.get())) {
      tuples.push_back(&f.pattern);
    }
    if (f.kind == Kind::kCompare && f.lhs.set && f.rhs.set) {
      if (names_this(f.lhs.set.get())) literal_tuples(*f.rhs.set);
      if (names_this(f.rhs.set.get())) literal_tuples(*f.lhs.set);
    }
  }

  void set(const ast::SetExpr& s) override {
    if (names_this(&s)) used();
  }

 private:
  bool names_this(const ast::SetExpr* s) const {
    return s != nullptr && s->kind == ast::SetExpr::Kind::kRelation && s->relation.text == name_;
  }
  void used() {
    if (!first_item) first_item = current_;
  }
  void literal_tuples(const ast::SetExpr& s) {
    for (const ast::Tuple& t : s.tuples) tuples.push_back(&t);
    if (s.left) literal_tuples(*s.left);
    if (s.right) literal_tuples(*s.right);
  }

  std::string name_;
  size_t current_ = 0;
};

/// `fluent name[…]…;` with the arity of the first tuple used with it; a column's domain lists
/// the constants the uses of that arity put there, in order of appearance, or is `String`
/// when they put none.
std::string relation_declaration(const std::string& name, const RelationUses& uses) {
  if (uses.tuples.empty()) return "fluent " + name + "[String];";
  const size_t arity = uses.tuples.front()->elements.size();
  std::string out = "fluent " + name;
  for (size_t column = 0; column < arity; ++column) {
    std::vector<std::string> values;
    for (const ast::Tuple* t : uses.tuples) {
      if (t->elements.size() != arity) continue;
      const ast::Atom& e = t->elements[column];
      if (e.kind != ast::Atom::Kind::kString) continue;
      if (std::find(values.begin(), values.end(), e.text) == values.end()) {
        values.push_back(e.text);
      }
    }
    if (values.empty()) {
      out += "[String]";
      continue;
    }
    out += "[{";
    for (size_t i = 0; i < values.size(); ++i) out += (i ? ", \"" : "\"") + values[i] + "\"";
    out += "}]";
  }
  return out + ";";
}

// ------------------------------------------------------------------ declare an action

class CallUses : public AstVisitor {
 public:
  CallUses(std::string name, uint32_t at) : name_(std::move(name)), at_(at) {}

  std::optional<size_t> first_item;
  const ast::Statement* call = nullptr;  // the call the diagnostic is about (else the first)

  void item(const ast::Item&, size_t index) override { current_ = index; }

  void statement(const ast::Statement& s) override {
    if (s.kind != ast::Statement::Kind::kCall || s.name.text != name_) return;
    if (!first_item) first_item = current_;
    const bool here = s.name.range.bytes.begin == at_ || s.range.bytes.begin == at_;
    if (call == nullptr || (here && !exact_)) {
      call = &s;
      exact_ = here;
    }
  }

 private:
  std::string name_;
  uint32_t at_;
  size_t current_ = 0;
  bool exact_ = false;
};

/// `action name($a, …)\nend action`: an argument that is a variable lends its name, the
/// others get `$a`, `$b`, … (names not taken yet).
std::string action_declaration(const std::string& name, const ast::Statement& call) {
  std::vector<std::string> names(call.arguments.size());
  std::set<std::string> taken;
  for (size_t i = 0; i < call.arguments.size(); ++i) {
    const ast::ValueExpr& arg = call.arguments[i];
    if (arg.parts.size() == 1 && arg.parts[0].kind == ast::Atom::Kind::kVariable &&
        taken.insert(arg.parts[0].text).second) {
      names[i] = arg.parts[0].text;
    }
  }
  size_t next = 0;
  for (std::string& n : names) {
    if (!n.empty()) continue;
    do {
      n = next < 26 ? std::string(1, static_cast<char>('a' + next)) : "p" + std::to_string(next);
      ++next;
    } while (!taken.insert(n).second);
  }
  std::string out = "action " + name + "(";
  for (size_t i = 0; i < names.size(); ++i) out += (i ? ", $" : "$") + names[i];
  return out + ")\nend action";
}

// ------------------------------------------------------------------ fix all

/// One edit turning `before` into `after` (their common start and end left out, on UTF-8
/// character boundaries).
std::optional<std::pair<ByteRange, std::string>> minimal_edit(const std::string& before,
                                                              const std::string& after) {
  if (before == after) return std::nullopt;
  size_t prefix = 0;
  while (prefix < before.size() && prefix < after.size() && before[prefix] == after[prefix]) {
    ++prefix;
  }
  while (prefix > 0 && (static_cast<unsigned char>(before[prefix]) & 0xC0) == 0x80) --prefix;
  size_t suffix = 0;
  while (suffix < before.size() - prefix && suffix < after.size() - prefix &&
         before[before.size() - 1 - suffix] == after[after.size() - 1 - suffix]) {
    ++suffix;
  }
  while (suffix > 0 &&
         (static_cast<unsigned char>(before[before.size() - suffix]) & 0xC0) == 0x80) {
    --suffix;
  }
  return std::make_pair(
      ByteRange{static_cast<uint32_t>(prefix), static_cast<uint32_t>(before.size() - suffix)},
      after.substr(prefix, after.size() - suffix - prefix));
}

/// What `yagi-lint --fix` would write into this document: every safe fix, in passes, with the
/// same refusals (syntax errors, a pass that makes things worse).
std::optional<json> fix_all(const Builder& b, const Document& document) {
  const Analysis& analysis = b.analysis();
  frontend::FileSystemLoader disk;
  frontend::OverlayLoader overlay(disk);
  for (FileId id = 0; id < analysis.program.sources.size(); ++id) {
    const SourceFile& file = analysis.program.sources.file(id);
    overlay.set(file.path, file.text);
  }
  const lint::FixResult result =
      lint::fix_program(document.path(), overlay, analysis.config, /*include_unsafe=*/false);
  const auto fixed = result.fixed.find(document.path());
  if (fixed == result.fixed.end()) return std::nullopt;
  const auto edit = minimal_edit(b.text(), fixed->second);
  if (!edit) return std::nullopt;
  return json::array({b.edit(edit->first, edit->second)});
}

}  // namespace

bool CodeActionKinds::allows(std::string_view kind) const {
  if (!only) return true;
  return std::any_of(only->begin(), only->end(), [&](const std::string& k) {
    return !k.empty() && kind.substr(0, k.size()) == k &&
           (kind.size() == k.size() || kind[k.size()] == '.');
  });
}

json code_actions(const Analysis& analysis, const Document& document, ByteRange range,
                  const CodeActionKinds& kinds, const DocsLinks& links, Encoding encoding) {
  json out = json::array();
  if (!analysis.program.loaded || analysis.file >= analysis.program.files.size()) return out;
  const Builder b(analysis, document, links, encoding);
  const std::string undeclared_relation(code_info(Code::kUndeclaredRelation).code);
  const std::string undeclared_callable(code_info(Code::kUndeclaredCallable).code);
  const ast::File& file = analysis.program.files[analysis.file];

  json fixable = json::array();    // the diagnostics the fix-all action fixes
  std::set<std::string> declared;  // one declaration per name, however many uses are in range
  bool safe_fix_in_range = false;
  for (const lint::Finding& f : analysis.lint.findings) {
    const Diagnostic& d = f.diagnostic;
    if (d.range.file != analysis.file) continue;
    const bool in_file =
        d.fix && !d.fix->edits.empty() &&
        std::all_of(d.fix->edits.begin(), d.fix->edits.end(),
                    [&](const TextEdit& e) { return e.range.file == analysis.file; });
    const bool safe = f.applicability == lint::Applicability::kSafe;
    if (in_file && safe) fixable.push_back(b.diagnostic(f));
    if (!touches(d.range.bytes, range)) continue;
    safe_fix_in_range = safe_fix_in_range || (in_file && safe);
    if (!kinds.allows(kQuickFixKind)) continue;
    if (in_file && (f.applicability || f.core)) {
      json edits = json::array();
      for (const TextEdit& e : d.fix->edits) edits.push_back(b.edit(e.range.bytes, e.new_text));
      const bool unsafe = f.applicability == lint::Applicability::kUnsafe;
      out.push_back(b.action(d.fix->title + (unsafe ? " (unsafe)" : ""), kQuickFixKind,
                             json::array({b.diagnostic(f)}), std::move(edits), !unsafe));
    }
    const std::string name(
        b.text().substr(d.range.bytes.begin, d.range.bytes.end - d.range.bytes.begin));
    if (d.code == undeclared_relation && declared.insert(name).second &&
        analysis.model.action(name) == nullptr && analysis.model.procedure(name) == nullptr) {
      RelationUses uses(name);
      uses.walk(file);
      const size_t first = uses.first_item.value_or(file.items.size());
      out.push_back(b.action(
          "declare the fluent `" + name + "`", kQuickFixKind, json::array({b.diagnostic(f)}),
          json::array({insert_declaration(b, first, relation_declaration(name, uses), true)}),
          false));
    }
    if (d.code == undeclared_callable && declared.insert("(" + name).second &&
        analysis.model.relation(name) == nullptr && analysis.model.event(name) == nullptr) {
      CallUses uses(name, d.range.bytes.begin);
      uses.walk(file);
      if (uses.call != nullptr) {
        out.push_back(b.action(
            "declare the action `" + name + "`", kQuickFixKind, json::array({b.diagnostic(f)}),
            json::array({insert_declaration(b, *uses.first_item,
                                            action_declaration(name, *uses.call), false)}),
            false));
      }
    }
  }

  // Fixing everything re-lints the program in passes, so a request that does not ask for
  // the kind by name (a light bulb) gets it only next to a finding it fixes.
  const bool wanted = kinds.only ? kinds.allows(kFixAllKind) : safe_fix_in_range;
  if (!fixable.empty() && wanted) {
    if (std::optional<json> edits = fix_all(b, document)) {
      out.push_back(b.action("Fix all safe yagi-lint findings", kFixAllKind, std::move(fixable),
                             std::move(*edits), false));
    }
  }
  return out;
}

}  // namespace yagi::lsp
