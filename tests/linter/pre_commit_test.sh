#!/usr/bin/env bash
# Runs Debian's real pre-commit, offline, against a scratch git repository whose
# .pre-commit-config.yaml uses this repository's .pre-commit-hooks.yaml: a commit of a bad
# program is blocked, a good one goes through. The hooks are `language: system`, so the
# built yagi-lint (and yagi-fmt, when given) is put on PATH. The hooks file is copied into a
# scratch "hooks repository" and committed there, because pre-commit clones a hooks repository
# at a commit and this checkout's copy may not be committed yet.
#
# Usage: pre_commit_test.sh YAGI_LINT SOURCE_DIR [YAGI_FMT]
set -euo pipefail
lint="$(cd "$(dirname "$1")" && pwd)/$(basename "$1")"
src="$(cd "$2" && pwd)"
fmt="${3:-}"
if ! command -v pre-commit >/dev/null; then
  echo "pre-commit is not installed (Debian package pre-commit; scripts/bootstrap.sh installs it)"
  exit 1
fi
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
export PRE_COMMIT_HOME="$tmp/cache" HOME="$tmp/home" GIT_CONFIG_NOSYSTEM=1
mkdir -p "$HOME" "$tmp/bin"
git config --global user.email test@example.invalid
git config --global user.name "pre-commit test"
git config --global init.defaultBranch main
ln -s "$lint" "$tmp/bin/yagi-lint"
hooks="  - id: yagi-lint"
if [ -n "$fmt" ]; then
  ln -s "$(cd "$(dirname "$fmt")" && pwd)/$(basename "$fmt")" "$tmp/bin/yagi-fmt"
  hooks="$hooks
  - id: yagi-fmt"
fi
export PATH="$tmp/bin:$PATH"

git init -q "$tmp/hooks"
cp "$src/.pre-commit-hooks.yaml" "$tmp/hooks/"
git -C "$tmp/hooks" add .pre-commit-hooks.yaml
git -C "$tmp/hooks" commit -q -m hooks
rev="$(git -C "$tmp/hooks" rev-parse HEAD)"

git init -q "$tmp/work"
cd "$tmp/work"
cat >.pre-commit-config.yaml <<YAML
repos:
- repo: $tmp/hooks
  rev: $rev
  hooks:
$hooks
YAML
git add .pre-commit-config.yaml
git commit -q -m config
pre-commit install >/dev/null

passed=0
failed=0
# A program with an error (an undeclared relation) must not get in.
printf 'fluent on;\non = {<>};\nundeclared;\n' >bad.y
git add bad.y
if git commit -q -m bad >"$tmp/log" 2>&1; then
  echo "FAIL: the bad commit went through"; cat "$tmp/log"; failed=$((failed + 1))
elif grep -q "E020" "$tmp/log" && grep -q "yagi-lint.*Failed" "$tmp/log"; then
  passed=$((passed + 1))
else
  echo "FAIL: blocked, but not by yagi-lint's E020:"; cat "$tmp/log"; failed=$((failed + 1))
fi
[ "$(git rev-list --count HEAD)" -eq 1 ] && passed=$((passed + 1)) || failed=$((failed + 1))

# The same file, fixed, goes through (and so does a sample of this repository).
git reset -q bad.y
rm bad.y
printf 'fluent on;\non = {<>};\non;\n' >good.y
cp "$src/samples/hello.y" hello.y
git add good.y hello.y
if git commit -q -m good >"$tmp/log" 2>&1; then
  passed=$((passed + 1))
else
  echo "FAIL: the good commit was blocked:"; cat "$tmp/log"; failed=$((failed + 1))
fi
[ "$(git rev-list --count HEAD)" -eq 2 ] && passed=$((passed + 1)) || failed=$((failed + 1))
grep -q "yagi-lint.*Passed" "$tmp/log" && passed=$((passed + 1)) || {
  echo "FAIL: yagi-lint did not report Passed:"; cat "$tmp/log"; failed=$((failed + 1))
}

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
