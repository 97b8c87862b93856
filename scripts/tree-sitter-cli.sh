#!/usr/bin/env bash
# Runs the tree-sitter CLI (Debian 13's build, 0.22.6) on a Debian 12 machine.
#
# Debian 12 does not package the CLI and the npm package downloads a binary from outside the
# package registries, so we fetch Debian 13's tree-sitter-cli together with the libc6 and
# libgcc-s1 it needs, unpack them into a cache folder (never installed system-wide) and start
# the binary through that libc's dynamic loader.
#
# Usage: scripts/tree-sitter-cli.sh ARGS...      e.g. scripts/tree-sitter-cli.sh generate --abi 14
# Cache: $YAGI_TS_CACHE, default ~/.cache/yagi-tree-sitter-cli
set -euo pipefail

cache="${YAGI_TS_CACHE:-${HOME:-/tmp}/.cache/yagi-tree-sitter-cli}"
root="$cache/root"
cli="$root/usr/bin/tree-sitter"
loader="$root/usr/lib/x86_64-linux-gnu/ld-linux-x86-64.so.2"

mirror_uri() {
  # The first Debian (not security) mirror of the machine's own deb822 sources.
  local f
  for f in /etc/apt/sources.list.d/*.sources; do
    [ -r "$f" ] || continue
    awk '/^URIs:/ { for (i = 2; i <= NF; i++) if ($i !~ /security/) { print $i; exit } }' "$f"
  done | head -n 1
}

fetch() {
  local uri
  uri="$(mirror_uri)"
  if [ -z "$uri" ]; then
    echo "tree-sitter-cli.sh: no Debian mirror found in /etc/apt/sources.list.d/*.sources" >&2
    exit 1
  fi
  echo "tree-sitter-cli.sh: fetching Debian 13 tree-sitter-cli into $cache" >&2
  local apt="$cache/apt"
  rm -rf "$apt" "$root"
  mkdir -p "$apt/lists/partial" "$apt/archives/partial" "$apt/etc/preferences.d" \
    "$apt/etc/apt.conf.d" "$root" "$cache/debs"
  touch "$apt/status"
  echo "deb $uri trixie main" >"$apt/sources.list"
  local opts=(
    -o "Dir::Etc::SourceList=$apt/sources.list"
    -o "Dir::Etc::SourceParts=-"
    -o "Dir::Etc::Preferences=$apt/etc/preferences"
    -o "Dir::Etc::PreferencesParts=$apt/etc/preferences.d"
    -o "Dir::Etc::Parts=$apt/etc/apt.conf.d"
    -o "Dir::State::Lists=$apt/lists"
    -o "Dir::State::Status=$apt/status"
    -o "Dir::Cache=$apt"
    -o "Dir::Cache::Archives=$apt/archives"
    -o "APT::Architecture=amd64"
    -o "Debug::NoLocking=1"
    -o "APT::Sandbox::User=root"
  )
  apt-get "${opts[@]}" update -qq >&2
  (cd "$cache/debs" && rm -f ./*.deb && apt-get "${opts[@]}" download tree-sitter-cli libc6 libgcc-s1 >&2)
  local deb
  for deb in "$cache/debs"/*.deb; do dpkg -x "$deb" "$root"; done
}

if [ ! -x "$cli" ] || [ ! -e "$loader" ]; then
  # Several test processes may start at once on a fresh machine: fetch only once.
  mkdir -p "$cache"
  exec 9>"$cache/fetch.lock"
  flock 9
  if [ ! -x "$cli" ] || [ ! -e "$loader" ]; then
    fetch
  fi
  flock -u 9
fi

# A private CLI configuration whose only parser directory is this repository, so `highlight`
# and `tags` find tree-sitter-yagi. Written on every run: the checkout may have moved.
export TREE_SITTER_DIR="$cache/config"
repo="$(cd "$(dirname "$0")/.." && pwd)"
mkdir -p "$TREE_SITTER_DIR"
printf '{"parser-directories": ["%s"]}\n' "$repo" >"$TREE_SITTER_DIR/config.json.$$"
mv "$TREE_SITTER_DIR/config.json.$$" "$TREE_SITTER_DIR/config.json"

libs="$root/usr/lib/x86_64-linux-gnu:$root/lib/x86_64-linux-gnu"
exec "$loader" --library-path "$libs" "$cli" "$@"
