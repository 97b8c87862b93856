#!/usr/bin/env bash
# End-to-end tests of `yagi console`: scripted sessions on piped stdin (stdout carries only the
# program's output, diagnostics and failures go to stderr), and the line editor on a pseudo
# terminal (console_pty_test.py).
# Usage: console_test.sh YAGI_BINARY SOURCE_DIR
set -uo pipefail
. "$(dirname "$0")/../lib/harness.sh"
yagi="$(absolute "$1")"
src="$2"
harness_setup

# session NAME EXPECTED_EXIT ARGS... <<<INPUT : runs `yagi console ARGS` in $tmp on stdin,
# keeps stdout/stderr in $out/$err (harness_run of tests/lib/harness.sh).
harness_cmd=("$yagi" console)
harness_cwd="$tmp"
session() { harness_run "$@"; }
lacks() { # NAME HAYSTACK NEEDLE
  if grep -qF -- "$3" <<<"$2"; then fail "$1: output has '$3'; got: $2"; else ok; fi
}
equals() { # NAME ACTUAL EXPECTED
  if [ "$2" = "$3" ]; then ok; else fail "$1: got
$2
expected
$3"; fi
}

# Declare, assign, query: stdout is exactly the query's output, no prompt or banner.
session "declare assign query" 0 --seed 3 --choice first <<'EOF'
fluent f[String];
f = {"b", "a"};
f;
EOF
equals "declare assign query: stdout" "$out" 'f = {<"a">, <"b">};'
equals "declare assign query: stderr" "$err" "yagi console (seed 3, choice first, backend console)"

# Each input is independent: a failing statement reports its position and changes nothing
# after its last completed action; the next input runs on that state.
session "independence" 0 <<'EOF'
fluent g[{"1", "2", "3"}];
g += {"1"}; test <"2"> in g; g += {"3"};
g += {"2"};
g;
EOF
equals "independence: stdout" "$out" 'g = {<"1">, <"2">};'
contains "independence: position" "$err" "<input-2>:1:18: run failed: test is false: <\"2\"> in g"

# A multi-line procedure, then a call of it; an open `if` goes on over lines too.
session "multi-line" 0 <<'EOF'
fluent h[String];
proc fill($x)
  h += {<$x>};
  if <"b"> in h then
    h += {"both"};
  end if
end proc
fill("a");
fill("b");
h;
EOF
equals "multi-line: stdout" "$out" 'h = {<"a">, <"b">, <"both">};'
equals "multi-line: stderr" "$(sed 1d <<<"$err")" ""

# A syntax error is reported at its position in the input, and the session goes on.
session "syntax error" 0 <<'EOF'
fluent f[String];
f += ;
f = {"ok"};
f;
EOF
contains "syntax error: position" "$err" "<input-2>:1:"
contains "syntax error: code" "$err" "error:"
equals "syntax error: continues" "$out" 'f = {<"ok">};'

# A rejected input has no effect at all, its declarations included.
session "rejected input" 0 <<'EOF'
fluent a[String]; a += {"x"}; b += {"y"};
a;
fluent a[String];
a;
EOF
contains "rejected input: undeclared" "$err" "<input-1>:1:31: error: \`b\` is not a declared fluent or fact [E020]"
contains "rejected input: a is not declared" "$err" "<input-2>:1:1: error: \`a\` is not a declared fluent or fact [E020]"
lacks "rejected input: no redeclaration" "$err" "E025"
equals "rejected input: declared anew" "$out" "a = {};"

# :state prints every relation like `yagi run --print-state`; :reset forgets everything.
session ":state and :reset" 0 <<'EOF'
fluent f[String];
fact k[String][String];
k = {<"x", "y">};
:state
:reset
:state
f;
fluent f[{"1"}];
f = {"1"};
:state
EOF
equals ":state and :reset: stdout" "$out" 'f = {};
k = {<"x", "y">};
f = {<"1">};'
contains ":reset: forgets declarations" "$err" "<input-4>:1:1: error: \`f\` is not a declared fluent or fact [E020]"

# :load runs a sample into the session; its declarations are usable afterwards; loading it
# again is refused (a file is included once); an unreadable file is an error, not an exit.
session ":load" 0 <<EOF
:load $src/samples/hello.y
greet("you");
greeted;
:load $src/samples/hello.y
:load $tmp/missing.y
test <"you"> in greeted;
EOF
equals ":load: stdout" "$out" 'greeted = {<"world">};
greeted = {<"world">, <"you">};'
contains ":load: signal" "$err" "say Hello, world!"
contains ":load: signal of the call" "$err" "say Hello, you!"
contains ":load: twice" "$err" "is already part of the session"
contains ":load: missing" "$err" "cannot read $tmp/missing.y: no such file"
lacks ":load: last input fine" "$err" "run failed"

# A loaded file's errors are printed with its own name and line; nothing of it counts.
printf 'fluent f[String];\nf += {"a"};\ng;\n' >"$tmp/broken.y"
session ":load with errors" 0 <<'EOF'
:load broken.y
f;
EOF
contains ":load with errors: position" "$err" "broken.y:3:1: error: \`g\` is not a declared fluent or fact [E020]"
contains ":load with errors: not declared" "$err" "<input-1>:1:1: error: \`f\` is not a declared fluent or fact [E020]"

# Includes in an input are relative to the working directory; FILE is loaded first; a
# failure in a procedure reports the call stack with both files' positions.
mkdir -p "$tmp/lib"
printf 'fluent items[String];\n' >"$tmp/lib/items.y"
printf '@include "items.y";\nproc put($x)\n  items += {<$x>};\n  test <"stop"> in items;\nend proc\n' \
  >"$tmp/lib/put.y"
session "FILE and includes" 0 lib/put.y <<'EOF'
put("a");
@include "lib/items.y";
items;
EOF
contains "FILE: failure in a procedure" "$err" "lib/put.y:4:8: run failed: test is false: <\"stop\"> in items"
contains "FILE: call stack" "$err" "in proc put(\"a\"), called at <input-1>:1:1"
equals "FILE: state after the failure" "$out" 'items = {<"a">};'
session "unreadable FILE" 2 "$tmp/none.y" </dev/null
contains "unreadable FILE: message" "$err" "cannot read $tmp/none.y"

# A setting action reads its answer from the same piped stdin, on the line after the call.
session "setting action" 0 <<'EOF'
fluent at[String];
action where() external ($room)
effect: at = {<$room>};
signal: "where am I?";
end action
where();
kitchen
at;
EOF
equals "setting action: stdout" "$out" 'at = {<"kitchen">};'
contains "setting action: prompt" "$err" '$room?'

# Old statements never run again: the trace has each action once, and a failed statement
# is not re-run by later inputs; its later, never-run statements are dropped from the session
# (so a global only they assign stays unbound), its declarations stay.
session "no re-execution" 0 --backend console --choice first --seed 5 --trace "$tmp/trace.jsonl" <<'EOF'
fluent n[String];
action add($x) effect: n += {<$x>}; signal: "add " + $x; end action
add("1");
add("2"); test <"9"> in n; $late = "3"; fluent m[String];
add("4");
m += {"m"};
n += {<$late>};
n;
EOF
equals "no re-execution: trace" "$(grep -o '"args":\["[0-9]"\]' "$tmp/trace.jsonl" | tr '\n' ' ')" \
  '"args":["1"] "args":["2"] "args":["4"] '
contains "no re-execution: dropped global" "$err" "<input-7>:1:8: error:"
contains "no re-execution: dropped global code" "$err" "[E031]"
equals "no re-execution: state" "$out" 'n = {<"1">, <"2">, <"4">};'

# The `yagi run` options apply: --max-steps bounds each input on its own, --db keeps the
# store up to date with relations declared later, --choice/--seed make picks reproducible.
session "options" 0 --max-steps 2 --db "$tmp/state.db" --choice first <<'EOF'
fluent c[String];
c += {"1"}; c += {"2"}; c += {"3"};
c += {"4"}; c += {"5"};
fluent later[{"a", "b"}];
pick <$v> from {"b", "a"} such later += {<$v>}; end pick
EOF
contains "options: --max-steps" "$err" "stopped after 2 steps (--max-steps)"
if command -v sqlite3 >/dev/null; then
  equals "options: --db" "$(sqlite3 "$tmp/state.db" 'SELECT c1 FROM rel_0_c ORDER BY c1; SELECT c1 FROM rel_1_later;' | tr '\n' ' ')" \
    '1 2 4 5 a '
fi
session "bad option" 2 --choice sometimes </dev/null
contains "bad option: message" "$err" "--choice must be random or first"

# Commands: :help lists them, an unknown one is reported, :quit stops reading.
session "commands" 0 <<'EOF'
:help
:frobnicate
fluent f[String];
:quit
f = {"not run"};
EOF
for word in ":load FILE" ":state" ":reset" ":help" ":quit"; do
  contains "commands: help lists $word" "$out" "$word"
done
contains "commands: unknown" "$err" "unknown command :frobnicate"
lacks "commands: quit stops" "$out$err" "not run"

# End of input inside an open construct: the input is checked (its error reported), exit 0.
session "end of input" 0 <<'EOF'
proc p()
  f;
EOF
contains "end of input: unclosed" "$err" "<input-1>:1:1: error: \`proc\` at 1:1 is not closed"

# The line editor on a terminal: prompt, history, Ctrl-C, Ctrl-D.
if python3 -c 'import pty' 2>/dev/null; then
  if python3 "$src/tests/cli/console_pty_test.py" "$yagi" "$tmp"; then ok; else fail "pty test"; fi
fi

harness_summary
