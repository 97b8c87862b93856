#include "analysis.hpp"

#include <filesystem>

#include "yagi/frontend/overlay_loader.hpp"
#include "yagi/lint/config.hpp"

namespace yagi::lsp {
namespace {

lint::LintConfig config_for(const std::string& path) {
  if (path.empty() || path.front() != '/') return lint::LintConfig{};
  try {
    const auto found = lint::find_config(std::filesystem::path(path).parent_path().string());
    return found ? lint::load_config(*found) : lint::LintConfig{};
  } catch (const std::exception&) {
    return lint::LintConfig{};  // a broken configuration must not stop the editor's features
  }
}

}  // namespace

std::unique_ptr<Analysis> analyze(const Document& document,
                                  const std::map<std::string, const Document*>& open) {
  frontend::FileSystemLoader disk;
  frontend::OverlayLoader overlay(disk);
  for (const auto& [path, doc] : open) overlay.set(path, doc->text());
  overlay.set(document.path(), document.text());
  auto result = std::make_unique<Analysis>();
  result->program = frontend::load_program(document.path(), overlay);
  DiagnosticList core = result->program.diagnostics;
  if (result->program.loaded) {
    result->model = sema::analyze(result->program, core);
    result->lint = lint::lint(result->program, result->model, core, config_for(document.path()));
  }
  return result;
}

}  // namespace yagi::lsp
