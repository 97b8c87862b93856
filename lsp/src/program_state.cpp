#include "program_state.hpp"

namespace yagi::lsp {

bool has_program_errors(const Analysis& analysis) {
  if (!analysis.program.loaded) return true;
  for (const lint::Finding& finding : analysis.lint.findings) {
    const Diagnostic& d = finding.diagnostic;
    if (d.severity == Severity::kError && !d.code.empty() && d.code.front() != 'L') return true;
  }
  return false;
}

namespace {

/// " at line N" (of the document, or "of FILE" for an included file), or "".
std::string line_of(const Analysis& analysis, const SourceRange& range) {
  if (!range.valid() || range.file >= analysis.program.sources.size()) return "";
  const SourceFile& file = analysis.program.sources.file(range.file);
  const Position at = file.position(range.bytes.begin, Encoding::kUtf32);
  std::string text = " at line " + std::to_string(at.line + 1);
  if (range.file != analysis.file) text += " of " + file.path;
  return text;
}

std::string initial_description(const Analysis& analysis, const runtime::InitialState& initial) {
  std::string text = "Initial state (after the top-level initialisation, ";
  text += std::to_string(initial.statements_run) + " statement" +
          (initial.statements_run == 1 ? "" : "s") + "; no action has run)";
  if (initial.failure) {
    text += ". The initialisation failed" + line_of(analysis, initial.failure->range) + ": " +
            initial.failure->message + "; this is the state before it";
  } else if (initial.stopped_at) {
    text += ". It ends before the statement" + line_of(analysis, *initial.stopped_at) + ", which " +
            initial.stop_reason;
  }
  return text + ".";
}

std::string last_run_description(const LastRun& run) {
  std::string how = run.cancelled ? "cancelled" : run.ok ? "completed" : "failed";
  return "Final state of run " + std::to_string(run.run_id) + " (" + how + ", " +
         std::to_string(run.steps) + " step" + (run.steps == 1 ? "" : "s") + ").";
}

}  // namespace

StateLookup ProgramStates::state(const std::string& uri, const Analysis& analysis,
                                 uint64_t generation, const std::shared_ptr<const LastRun>& last) {
  Cached& cached = cache_[uri];
  if (cached.generation != generation || cached.analysis != &analysis) {
    cached = Cached{};
    cached.generation = generation;
    cached.analysis = &analysis;
    if (has_program_errors(analysis)) {
      cached.unavailable = "the program has errors";
    } else {
      cached.inspector = std::make_shared<runtime::Inspector>(analysis.program, analysis.model);
      const runtime::InitialState initial =
          runtime::initial_state(analysis.program, analysis.model);
      auto view = std::make_shared<StateView>();
      view->kind = StateView::Kind::kInitial;
      view->snapshot = initial.snapshot;
      view->description = initial_description(analysis, initial);
      view->inspector = cached.inspector;
      cached.initial = std::move(view);
    }
  }
  if (!cached.inspector) return StateLookup{nullptr, cached.unavailable};
  if (!last) return StateLookup{cached.initial, ""};
  if (cached.last_run_id != last->run_id) {
    auto view = std::make_shared<StateView>();
    view->kind = StateView::Kind::kLastRun;
    view->snapshot.state = cached.inspector->state_from(last->relations);
    view->snapshot.globals = last->globals;
    view->description = last_run_description(*last);
    view->inspector = cached.inspector;
    cached.last_run = std::move(view);
    cached.last_run_id = last->run_id;
  }
  return StateLookup{cached.last_run, ""};
}

}  // namespace yagi::lsp
