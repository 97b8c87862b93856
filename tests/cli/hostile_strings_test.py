#!/usr/bin/env python3
"""Hostile strings through `yagi run`: values with quotes, semicolons, SQL, shell
metacharacters, NUL bytes and bytes that are not UTF-8, answered on the console backend's
stdin, are stored in the --db database, printed and compared byte for byte, and never
executed — neither by SQLite (the schema is intact) nor by a shell (no file appears).

usage: hostile_strings_test.py YAGI
"""

import json
import os
import sqlite3
import subprocess
import sys
import tempfile

YAGI = os.path.abspath(sys.argv[1])

HOSTILE = [
    b"'); DROP TABLE yagi_relations; --",
    b'say "hi"; SELECT * FROM rel_0_got',
    b"a\x00b",                      # a NUL byte inside
    b"\xff\xfe not UTF-8 \xc3",     # invalid and truncated UTF-8
    b"$(touch pwned1) `touch pwned2`; touch pwned3 | cat",
    b"%s %n {} \\ ",
    b"Gr\xc3\xbc\xc3\x9fe \xf0\x9f\xa4\x96",   # valid UTF-8 for contrast
]

# Every answer is recorded by `ask`, then passed through `tell` (so it is an action argument
# and part of a signal), and compared with the same bytes written as literals in the source
# (except the NUL one: a source file cannot hold a NUL inside a literal).
PROGRAM = b"""\
fluent got[String];
fluent seen[String];
fact Expected[String];
action ask() external ($v)
effect: got += <$v>;
signal: "ask";
end action
action tell($x)
effect: seen += <$x>;
signal: "tell " + $x;
end action
""" + b"".join(b"ask();\n" for _ in HOSTILE) + b"""\
foreach <$x> in got do
  tell($x);
end for
test got == seen;
""" + b"Expected = {" + b", ".join(b'<"' + h + b'">' for h in HOSTILE if b"\x00" not in h
                                    and b'"' not in h) + b"""};
test Expected <= got;
got;
"""

failures = 0


def check(condition, what, detail=""):
    global failures
    print(("ok   " if condition else "FAIL ") + what + ("" if condition else f": {detail}"))
    if not condition:
        failures += 1


def main():
    with tempfile.TemporaryDirectory(prefix="yagi-hostile-") as tmp:
        program = os.path.join(tmp, "hostile.y")
        with open(program, "wb") as f:
            f.write(PROGRAM)
        db = os.path.join(tmp, "run.db")
        trace = os.path.join(tmp, "trace.jsonl")
        answers = b"".join(h + b"\n" for h in HOSTILE)
        result = subprocess.run(
            [YAGI, "run", program, "--seed", "1", "--db", db, "--trace", trace],
            input=answers, stdout=subprocess.PIPE, stderr=subprocess.PIPE, cwd=tmp,
            timeout=120)
        check(result.returncode == 0, "the run succeeds (both tests hold: exact comparison)",
              result.stderr.decode("utf-8", "replace")[-1500:])

        # Stored exactly: the database holds the very bytes, and its schema is intact.
        connection = sqlite3.connect(db)
        connection.text_factory = bytes
        check(connection.execute("PRAGMA integrity_check").fetchone()[0] == b"ok",
              "database integrity")
        relations = connection.execute(
            "SELECT name, table_name FROM yagi_relations ORDER BY position").fetchall()
        check([r[0] for r in relations] == [b"got", b"seen", b"Expected"],
              "yagi_relations is intact", relations)
        tables = {r[0] for r in connection.execute(
            "SELECT name FROM sqlite_master WHERE type = 'table'")}
        check(tables == {b"yagi_relations", b"rel_0_got", b"rel_1_seen", b"rel_2_Expected"},
              "no table was added or dropped", tables)
        for table in (b"rel_0_got", b"rel_1_seen"):
            rows = sorted(r[0] for r in connection.execute(f'SELECT c1 FROM "{table.decode()}"'))
            check(rows == sorted(HOSTILE), f"{table.decode()} holds exactly the hostile values",
                  rows)
        connection.close()

        # Printed exactly: `got;` prints every value's bytes between quotes.
        for h in HOSTILE:
            check(b'<"' + h + b'">' in result.stdout, f"printed verbatim: {h!r}",
                  result.stdout[:500])
        # The console backend prints each signal on stderr, bytes as they are.
        for h in HOSTILE:
            check(b"tell " + h + b"\n" in result.stderr, f"signal printed verbatim: {h!r}")

        # Never executed by a shell.
        for name in ("pwned1", "pwned2", "pwned3"):
            check(not os.path.exists(os.path.join(tmp, name)), f"no file {name} was created")

        # The trace is JSON: NUL is \u0000, a byte that is not UTF-8 becomes U+FFFD (JSON
        # cannot carry it); the run does not fail on it.
        with open(trace, encoding="utf-8") as f:
            entries = [json.loads(line) for line in f]
        bindings = [e["bindings"]["$v"] for e in entries if e["action"] == "ask"]
        check(len(bindings) == len(HOSTILE), "the trace has every answer", bindings)
        check("a\x00b" in bindings, "the trace keeps the NUL byte", bindings)
        check("\ufffd\ufffd not UTF-8 \ufffd" in bindings,
              "the trace replaces bytes that are not UTF-8 with U+FFFD", bindings)

    if failures:
        print(f"{failures} check(s) failed")
        sys.exit(1)
    print("all hostile-string checks passed")


if __name__ == "__main__":
    main()
