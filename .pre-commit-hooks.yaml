# pre-commit hooks for YAGI programs (docs/pre-commit.md). Both run the tools installed on
# the machine (`language: system`): build them and put them on PATH first. pre-commit's file
# identification knows no YAGI type (`.y` is not even Yacc to it), so files are picked by
# extension and required to be text.
- id: yagi-lint
  name: yagi-lint
  description: Lint YAGI programs (every `yagi check` diagnostic plus the lint rules).
  entry: yagi-lint --force-exclude
  language: system
  files: '\.(y|yagi)$'
  types: [text]
  # One process sees every named file, so a file that another named file includes is linted
  # as part of that program and shared-file findings are decided once (docs/linting.md).
  require_serial: true
  minimum_pre_commit_version: "2.9.2"
- id: yagi-fmt
  name: yagi-fmt
  description: Check that YAGI programs are formatted (yagi-fmt --check; it changes nothing).
  entry: yagi-fmt --check
  language: system
  files: '\.(y|yagi)$'
  types: [text]
  minimum_pre_commit_version: "2.9.2"
