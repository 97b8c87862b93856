#!/usr/bin/env bash
# Fails when the committed generated parser (src/parser.c, grammar.json, node-types.json)
# differs from what grammar.js generates. Runs the generator in a scratch copy.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
grammar="$here/tree-sitter-yagi"
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
cp "$grammar/grammar.js" "$grammar/package.json" "$grammar/tree-sitter.json" "$scratch/"
(cd "$scratch" && "$here/scripts/tree-sitter-cli.sh" generate --abi 14 --no-bindings >/dev/null)
status=0
for f in parser.c grammar.json node-types.json tree_sitter/parser.h; do
  if ! cmp -s "$scratch/src/$f" "$grammar/src/$f"; then
    echo "tree-sitter-yagi/src/$f is stale: run 'cd tree-sitter-yagi && ../scripts/tree-sitter-cli.sh generate --abi 14 --no-bindings' and commit the result" >&2
    status=1
  fi
done
[ "$status" -eq 0 ] && echo "generated parser is current"
exit "$status"
