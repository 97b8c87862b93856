#include "analysis.hpp"

#include <filesystem>

#include "yagi/frontend/overlay_loader.hpp"
#include "yagi/lint/config.hpp"

namespace yagi::lsp {
namespace {

/// The configuration for the document at `path`: `given` if set, else the nearest one, else
/// the defaults. A configuration that cannot be used leaves the defaults and says why.
lint::LintConfig config_for(const std::string& path, const std::optional<std::string>& given,
                            std::string& error) {
  std::optional<std::string> file = given;
  try {
    if (!file && !path.empty() && path.front() == '/') {
      file = lint::find_config(std::filesystem::path(path).parent_path().string());
    }
    if (!file) return lint::LintConfig{};
    std::error_code missing;
    if (!std::filesystem::is_regular_file(*file, missing)) {
      error = *file + ": no such file";
      return lint::LintConfig{};
    }
    return lint::load_config(*file);
  } catch (const std::exception& e) {
    // A broken configuration must not stop the editor's features; the server reports it.
    error = e.what();
    return lint::LintConfig{};
  }
}

}  // namespace

std::unique_ptr<Analysis> analyze(const Document& document,
                                  const std::map<std::string, const Document*>& open,
                                  const std::optional<std::string>& lint_config) {
  frontend::FileSystemLoader disk;
  frontend::OverlayLoader overlay(disk);
  for (const auto& [path, doc] : open) overlay.set(path, doc->text());
  overlay.set(document.path(), document.text());
  auto result = std::make_unique<Analysis>();
  result->program = frontend::load_program(document.path(), overlay);
  DiagnosticList core = result->program.diagnostics;
  if (result->program.loaded) {
    result->model = sema::analyze(result->program, core);
    result->config = config_for(document.path(), lint_config, result->config_error);
    result->lint = lint::lint(result->program, result->model, core, result->config);
  }
  return result;
}

}  // namespace yagi::lsp
