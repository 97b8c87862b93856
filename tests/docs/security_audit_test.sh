#!/usr/bin/env bash
# Backs docs/security.md with the code: which binaries may start processes, load libraries or
# use the network at all (the C library functions they import, `nm -u`), and where in the
# sources the two allowed ones are (the process: backend's child, the plug-in loader).
# Usage: security_audit_test.sh SOURCE_DIR YAGI YAGI_LSP YAGI_LINT YAGI_FMT
set -uo pipefail
src="$1"
yagi="$2"
lsp="$3"
lint="$4"
fmt="$5"
status=0

imports() { nm -u --format=posix "$1" | awk '{print $1}' | sed 's/@.*//' | sort -u; }

# check BINARY FORBIDDEN_REGEX WHAT
check() {
  local found
  found="$(imports "$1" | grep -Ex "$2" | tr '\n' ' ')"
  if [ -n "$found" ]; then
    echo "FAIL: $(basename "$1") imports $found($3)"
    status=1
  else
    echo "ok   $(basename "$1"): $3"
  fi
}

shell='system|popen|fork|vfork|execl|execlp|execle|execv|execve|execvp|execvpe|posix_spawnp'
network='socket|connect|bind|listen|accept|accept4|getaddrinfo|gethostbyname'
# yagi and yagi-lsp run programs: posix_spawn (the process: backend's /bin/sh -c COMMAND) and
# dlopen (plugin:PATH) are theirs; nothing else starts a process, and nothing uses the network.
for b in "$yagi" "$lsp"; do
  check "$b" "$shell" "no other way to start a process than the process: backend's posix_spawn"
  check "$b" "$network" "no network"
done
for b in "$lint" "$fmt"; do
  check "$b" "$shell|posix_spawn|dlopen" "starts no process, loads no library"
  check "$b" "$network" "no network"
done

# The two allowed calls, each in one file.
cd "$src" || exit 2
where() {
  grep -rln --include='*.cpp' --include='*.hpp' "$1" interpreter/src interpreter/include lsp/src \
    linter formatter | sort | tr '\n' ' '
}
[ "$(where 'posix_spawn(')" = "interpreter/src/runtime/backends/child_process.cpp " ] &&
  echo "ok   posix_spawn only in the process backend's child_process.cpp" ||
  { echo "FAIL: posix_spawn in $(where 'posix_spawn(')"; status=1; }
[ "$(where 'dlopen(')" = "interpreter/src/runtime/backends/plugin_backend.cpp " ] &&
  echo "ok   dlopen only in the plug-in loader, plugin_backend.cpp" ||
  { echo "FAIL: dlopen in $(where 'dlopen(')"; status=1; }
exit $status
