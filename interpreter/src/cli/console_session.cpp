#include "console_session.hpp"

#include <map>
#include <stdexcept>
#include <variant>

#include "diagnostic_output.hpp"
#include "yagi/sema/model.hpp"

namespace yagi::cli {

namespace {

constexpr const char* kRoot = "<console>";

std::string include_line(const std::string& path) { return "@include \"" + path + "\";\n"; }

/// Spaces over `range`, newlines kept, so every other position in the file stays the same.
void blank(std::string& text, ByteRange range) {
  for (uint32_t i = range.begin; i < range.end && i < text.size(); ++i) {
    if (text[i] != '\n') text[i] = ' ';
  }
}

bool contains(const SourceRange& outer, const SourceRange& inner) {
  return outer.file == inner.file && outer.bytes.begin <= inner.bytes.begin &&
         inner.bytes.begin < outer.bytes.end;
}

/// Whether a top-level statement binds a variable (a global) anywhere in it.
bool assigns_variable(const ast::Statement& statement) {
  if (statement.kind == ast::Statement::Kind::kVariableAssign) return true;
  const auto in_block = [](const ast::Block& block) {
    for (const ast::Statement& inner : block.statements) {
      if (assigns_variable(inner)) return true;
    }
    return false;
  };
  if (in_block(statement.body) || (statement.else_body && in_block(*statement.else_body))) {
    return true;
  }
  for (const ast::Block& branch : statement.branches) {
    if (in_block(branch)) return true;
  }
  return false;
}

/// Where a failure entered the top-level statement that failed: the call site of the
/// outermost frame, else the failing statement or expression itself.
SourceRange top_level_anchor(const runtime::Failure& failure) {
  for (auto frame = failure.stack.rbegin(); frame != failure.stack.rend(); ++frame) {
    if (frame->call_site.valid()) return frame->call_site;
  }
  return failure.range;
}

}  // namespace

struct ConsoleSession::Checked {
  std::unique_ptr<frontend::Program> program;
  sema::SemanticModel model;
  DiagnosticList diagnostics;
};

ConsoleSession::ConsoleSession(runtime::SystemInterface& system, runtime::RunOptions options,
                               std::ostream& errors)
    : system_(system), options_(std::move(options)), errors_(errors) {
  reset();
}

ConsoleSession::~ConsoleSession() = default;

void ConsoleSession::reset() {
  interpreter_.reset();  // before the program it refers to
  includes_.clear();
  overlay_ = std::make_unique<frontend::OverlayLoader>(files_);
  current_ = check("");
  session_files_ = static_cast<FileId>(current_->program->sources.size());
  interpreter_ = std::make_unique<runtime::Interpreter>(*current_->program, current_->model,
                                                        system_, options_);
}

std::string ConsoleSession::format_state() const { return interpreter_->format_state(); }

std::string ConsoleSession::root_text() const {
  std::string text;
  for (const std::string& line : includes_) text += line;
  return text;
}

std::unique_ptr<ConsoleSession::Checked> ConsoleSession::check(const std::string& root_text) {
  overlay_->set(kRoot, root_text);
  auto checked = std::make_unique<Checked>();
  checked->program = std::make_unique<frontend::Program>(frontend::load_program(kRoot, *overlay_));
  checked->diagnostics.append(checked->program->diagnostics);
  checked->model = sema::analyze(*checked->program, checked->diagnostics);
  checked->diagnostics.sort();
  return checked;
}

ConsoleSession::Result ConsoleSession::submit(const std::string& text) {
  const std::string name = "<input-" + std::to_string(++inputs_) + ">";
  overlay_->set(name, text);
  const Result result = add(name, true);
  if (result == Result::kRejected) overlay_->remove(name);
  return result;
}

ConsoleSession::Result ConsoleSession::load(const std::string& path) {
  if (path.find_first_of("\"\n") != std::string::npos) {
    errors_ << "yagi console: cannot load " << path << ": the path contains a '\"' or a newline\n";
    return Result::kUnreadable;
  }
  std::string error;
  if (!overlay_->read(path, error)) {
    errors_ << "yagi console: cannot read " << path << ": " << error << "\n";
    return Result::kUnreadable;
  }
  return add(path, false);
}

// Prints the diagnostics of the new entry: those in files the session did not have before,
// and those in the root's new line (an include that failed). If the program has errors and
// none of them is there, the new entry still caused them, so all errors are printed. True
// when there are errors.
bool ConsoleSession::print_new_diagnostics(const Checked& candidate, uint32_t root_bytes) const {
  const FileId first_new = session_files_;
  std::vector<const Diagnostic*> shown;
  bool error_shown = false;
  for (const Diagnostic& d : candidate.diagnostics.all()) {
    const bool is_new =
        d.range.file >= first_new || (d.range.file == 0 && d.range.bytes.begin >= root_bytes);
    if (!is_new) continue;
    shown.push_back(&d);
    error_shown = error_shown || d.severity == Severity::kError;
  }
  const bool errors = candidate.diagnostics.has_errors();
  if (errors && !error_shown) {
    for (const Diagnostic& d : candidate.diagnostics.all()) {
      if (d.severity == Severity::kError) shown.push_back(&d);
    }
  }
  const SourceManager& sources = candidate.program->sources;
  for (const Diagnostic* d : shown) {
    if (!d->range.valid()) {
      errors_ << "?: " << severity_name(d->severity) << ": " << d->message << " [" << d->code
              << "]\n";
      continue;
    }
    print_text(errors_, LocatedDiagnostic{sources.file(d->range.file).path,
                                          sources.start_of(d->range), sources.end_of(d->range), d});
  }
  return errors;
}

ConsoleSession::Result ConsoleSession::add(const std::string& include_path, bool typed) {
  const std::string old_root = root_text();
  const std::string line = include_line(include_path);
  std::unique_ptr<Checked> candidate = check(old_root + line);
  overlay_->set(kRoot, old_root);  // until the entry is accepted

  const frontend::Program& program = *candidate->program;
  const ast::Item* entry = program.files.empty() || program.files[0].items.empty()
                               ? nullptr
                               : &program.files[0].items.back();
  const auto* include = entry ? std::get_if<ast::IncludeDirective>(&entry->node) : nullptr;
  if (include == nullptr) {
    errors_ << "yagi console: internal error: the session program lost its last entry\n";
    return Result::kRejected;
  }
  const FileId first_new = session_files_;
  if (include->resolved != kNoFile && include->resolved < first_new) {
    errors_ << "yagi console: " << include_path
            << " is already part of the session (a file is included only once)\n";
    return Result::kRejected;
  }
  if (print_new_diagnostics(*candidate, static_cast<uint32_t>(old_root.size()))) {
    return Result::kRejected;
  }
  size_t first_item = 0;
  while (first_item < program.items.size() && program.items[first_item] != entry) ++first_item;

  runtime::Outcome outcome;
  try {
    outcome = interpreter_->run_extension(program, candidate->model, first_item);
  } catch (const std::invalid_argument& error) {
    errors_ << "yagi console: internal error: " << error.what() << "\n";
    return Result::kRejected;
  }
  // The interpreter runs the new program now: it becomes the session's, and the texts of its
  // new files are kept as they were read.
  current_ = std::move(candidate);
  includes_.push_back(line);
  overlay_->set(kRoot, old_root + line);
  const SourceManager& sources = current_->program->sources;
  session_files_ = static_cast<FileId>(sources.size());
  for (FileId id = first_new; id < sources.size(); ++id) {
    overlay_->set(sources.file(id).path, sources.file(id).text);
  }
  if (!outcome.ok && outcome.failure) print_failure(errors_, sources, *outcome.failure);
  prune(first_item, outcome, typed);
  return outcome.ok ? Result::kOk : Result::kFailed;
}

void ConsoleSession::prune(size_t first_item, const runtime::Outcome& outcome, bool typed) {
  const frontend::Program& program = *current_->program;
  size_t failed = program.items.size();  // the first statement that did not complete
  if (!outcome.ok) {
    failed = first_item;  // unless the failure says where: nothing is known to have completed
    const SourceRange anchor = outcome.failure ? top_level_anchor(*outcome.failure) : SourceRange{};
    for (size_t i = first_item; i < program.items.size() && anchor.valid(); ++i) {
      const auto* statement = std::get_if<ast::Statement>(&program.items[i]->node);
      if (statement != nullptr && contains(statement->range, anchor)) {
        failed = i;
        break;
      }
    }
  }
  std::map<FileId, std::string> blanked;
  bool only_statements = true;  // the entry is nothing but blanked statements now
  bool unbinds = false;         // a blanked statement would have bound a variable
  for (size_t i = first_item + 1; i < program.items.size(); ++i) {
    const auto* statement = std::get_if<ast::Statement>(&program.items[i]->node);
    const bool binds = statement != nullptr && assigns_variable(*statement);
    if (statement == nullptr || !statement->range.valid() || (i < failed && binds)) {
      only_statements = false;
      continue;
    }
    unbinds = unbinds || binds;
    const FileId file = statement->range.file;
    auto it = blanked.find(file);
    if (it == blanked.end()) it = blanked.emplace(file, program.sources.file(file).text).first;
    blank(it->second, statement->range.bytes);
  }
  for (const auto& [file, text] : blanked) overlay_->set(program.sources.file(file).path, text);
  if (unbinds && check(root_text())->diagnostics.has_errors()) {
    // A declaration of the entry reads a variable only a statement that did not run binds:
    // keep the text as it was (the variable is unbound at run time).
    for (const auto& [file, text] : blanked) {
      overlay_->set(program.sources.file(file).path, program.sources.file(file).text);
    }
    return;
  }
  if (typed && only_statements) {
    // A typed input left with blanks and comments only: the session need not load it again.
    const FileId file = static_cast<FileId>(program.sources.size() - 1);
    overlay_->remove(program.sources.file(file).path);
    includes_.pop_back();
    overlay_->set(kRoot, root_text());
    --session_files_;
  }
}

}  // namespace yagi::cli
