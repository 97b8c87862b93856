#!/bin/sh
# yagi-lsp --check on a sample prints every feature's answer as JSON; a missing file fails.
# usage: check_mode_test.sh YAGI_LSP REPO
set -eu
lsp=$1
repo=$2
out=$("$lsp" --check "$repo/samples/hello.y")
python3 - "$out" <<'PY'
import json, sys
report = json.loads(sys.argv[1])
for key in ("diagnostics", "documentSymbol", "foldingRange", "formatting", "completionAtEnd",
            "symbols"):
    assert key in report, key
assert report["diagnostics"] == [], report["diagnostics"]
assert [s["name"] for s in report["documentSymbol"]] == ["greeted", "greet"]
greeted = next(s for s in report["symbols"] if s["name"] == "greeted")
assert "Everyone greeted so far." in greeted["hover"]["contents"]["value"]
assert len(greeted["references"]) == 5, greeted["references"]
assert greeted["prepareRename"]["placeholder"] == "greeted", greeted["prepareRename"]
assert "greet" in report["completionAtEnd"]
tokens = report["semanticTokens"]
assert len(tokens) % 5 == 0 and len(tokens) >= 5 * 5, tokens
assert tokens[3::5].count(0) >= 3, tokens  # `greeted` (fluent) is declared and read
# Code lenses: run the program above its first statement, evaluate the top-level test.
lenses = [(l["command"]["title"], l["range"]["start"]["line"]) for l in report["codeLens"]]
assert lenses == [("▶ Run program", 16), ("Evaluate", 17)], lenses
assert report["codeLens"][1]["command"]["arguments"][0]["expression"] == '<"world"> in greeted'
# The initial state: greet("world") acts, so the initialisation ends before it.
initial = report["initialState"]
assert initial["relations"] == {"greeted": []}, initial
assert "calls an action or procedure" in initial["description"], initial
assert "Value." in greeted["hover"]["contents"]["value"]
PY
if "$lsp" --check "$repo/no/such/file.y" 2>/dev/null; then
  echo "expected a failure for a missing file" >&2
  exit 1
fi
echo "check mode ok"
