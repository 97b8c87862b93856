#!/usr/bin/env bash
# Runs every code block of docs/language-tour.md, so the tour stays true.
#
# The blocks run in one scratch directory, in document order, with a `samples` link to the
# repository's samples/ in it (the tour's commands are written from the repository root).
# HTML comments between two blocks are markers for the next block:
#
#   ```yagi   a complete program, written to tour-NN.y (or the `name:`) and run with
#             `yagi run FILE --backend console --choice first` (options from `run:`; a
#             --backend or --choice given there replaces the default), stdin /dev/null
#   ```sh     a shell session, run with bash -e in the scratch directory; `yagi` is the
#             binary under test
#   ```json   must parse as JSON
#   ```text   with a `stdout` or `stderr` marker: must equal that stream of the previous
#             yagi/sh block (ignoring whitespace); otherwise not checked
#
#   <!-- run: OPTIONS -->      options for `yagi run` (shell words)
#   <!-- name: FILE -->        the file name to write the block to
#   <!-- file: FILE -->        only write the block to FILE (a library, a scenario); no run
#   <!-- stdin: LINE -->       standard input, one line; or the lines between
#                              `<!-- stdin:` and `-->`
#   <!-- expect-exit: N -->    the expected exit status (default 0)
#   <!-- stdout --> / <!-- stderr -->   see ```text above
#
# Usage: language_tour_test.sh YAGI_BINARY SOURCE_DIR
set -uo pipefail
yagi="$1"
src="$2"
exec python3 - "$yagi" "$src" <<'PYTHON'
import json, os, re, shlex, subprocess, sys, tempfile

yagi, src = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
doc = os.path.join(src, "docs", "language-tour.md")
lines = open(doc, encoding="utf-8").read().split("\n")
work = tempfile.mkdtemp(prefix="yagi-tour-")
os.symlink(os.path.join(src, "samples"), os.path.join(work, "samples"))

# Collect blocks with the markers standing before them.
blocks, markers, i = [], {}, 0
while i < len(lines):
    line = lines[i]
    m = re.match(r"^\s*<!--\s*([a-z-]+)\s*(?::(.*?))?\s*(-->)?\s*$", line)
    if m and not line.strip().startswith("```"):
        key, value, closed = m.group(1), (m.group(2) or "").strip(), m.group(3)
        if not closed:                       # a multi-line marker: lines up to -->
            body = []
            i += 1
            while i < len(lines) and lines[i].strip() != "-->":
                body.append(lines[i])
                i += 1
            value = "\n".join(([value] if value else []) + body)
        markers[key] = value
        i += 1
        continue
    fence = re.match(r"^```(\w*)\s*$", line)
    if fence:
        start, lang, body = i + 1, fence.group(1), []
        i += 1
        while i < len(lines) and not lines[i].startswith("```"):
            body.append(lines[i])
            i += 1
        blocks.append({"lang": lang, "line": start, "text": "\n".join(body) + "\n",
                       "markers": markers})
        markers = {}
    i += 1

passed = failed = 0
last = None           # (stdout, stderr) of the last block that ran
counter = 0

def squash(text):
    return re.sub(r"\s+", "", text)

def report(ok, block, what, detail=""):
    global passed, failed
    where = f"line {block['line']} ({block['lang']}{', ' + what if what else ''})"
    if ok:
        passed += 1
        print(f"ok   {where}")
    else:
        failed += 1
        print(f"FAIL {where}: {detail}")

def stdin_of(markers):
    if "stdin" in markers:
        return (markers["stdin"] + "\n").encode()
    return b""

def check_exit(block, status, out, err, what):
    expected = int(block["markers"].get("expect-exit", "0"))
    detail = f"exit {status}, expected {expected}\n     stdout: {out[-600:]!r}\n     stderr: {err[-600:]!r}"
    report(status == expected, block, what, detail)

yagi_blocks = 0
for block in blocks:
    mk, lang = block["markers"], block["lang"]
    if "file" in mk:
        path = os.path.join(work, mk["file"])
        os.makedirs(os.path.dirname(path), exist_ok=True)
        open(path, "w", encoding="utf-8").write(block["text"])
        if lang == "json":
            try:
                json.loads(block["text"])
                report(True, block, mk["file"])
            except ValueError as error:
                report(False, block, mk["file"], f"invalid JSON: {error}")
        continue
    if lang == "yagi":
        yagi_blocks += 1
        counter += 1
        name = mk.get("name", f"tour-{counter:02d}.y")
        open(os.path.join(work, name), "w", encoding="utf-8").write(block["text"])
        options = shlex.split(mk.get("run", ""))
        if not any(o == "--backend" or o.startswith("--backend=") for o in options):
            options += ["--backend", "console"]
        if not any(o == "--choice" or o.startswith("--choice=") for o in options):
            options += ["--choice", "first"]
        command = [yagi, "run", name] + options
        try:
            run = subprocess.run(command, cwd=work, input=stdin_of(mk), capture_output=True,
                                 timeout=60)
            out, err, status = run.stdout.decode(), run.stderr.decode(), run.returncode
        except subprocess.TimeoutExpired:
            out, err, status = "", "timed out after 60 s", -1
        last = (out, err)
        check_exit(block, status, out, err, name + (" " + " ".join(options)))
    elif lang == "sh":
        script = f'set -e\nyagi() {{ "{yagi}" "$@"; }}\n' + block["text"]
        try:
            run = subprocess.run(["bash", "-c", script], cwd=work, input=stdin_of(mk),
                                 capture_output=True, timeout=120)
            out, err, status = run.stdout.decode(), run.stderr.decode(), run.returncode
        except subprocess.TimeoutExpired:
            out, err, status = "", "timed out after 120 s", -1
        last = (out, err)
        check_exit(block, status, out, err, "shell")
    elif lang == "json":
        try:
            json.loads(block["text"])
            report(True, block, "")
        except ValueError as error:
            report(False, block, "", f"invalid JSON: {error}")
    elif lang == "text" and ("stdout" in mk or "stderr" in mk):
        stream = "stdout" if "stdout" in mk else "stderr"
        if last is None:
            report(False, block, stream, "no block ran before it")
            continue
        actual = last[0] if stream == "stdout" else last[1]
        report(squash(actual) == squash(block["text"]), block, stream,
               f"the previous block's {stream} was:\n{actual}")

if yagi_blocks == 0:
    print("FAIL no ```yagi block found")
    failed += 1
print(f"{passed} passed, {failed} failed")
sys.exit(0 if failed == 0 and passed > 0 else 1)
PYTHON
