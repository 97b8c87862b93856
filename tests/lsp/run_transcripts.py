#!/usr/bin/env python3
"""Runs protocol transcripts against the real yagi-lsp binary over stdio.

usage: run_transcripts.py YAGI_LSP FIXTURE.jsonl...

A transcript is one JSON value per line (blank lines and lines starting with `//` are
comments):

  {"send": MESSAGE}        a client message; consecutive sends go out in one write, so a
                           `$/cancelRequest` right behind its request reaches the server first
  {"send_raw": "TEXT"}     bytes written as they are (for malformed framing), no header added
  {"expect": PATTERN}      the next server message must match PATTERN
  {"expect_any_order": [PATTERN, ...]}
                           the next N server messages must match the N patterns, in any
                           order (for messages sent from two threads, e.g. a response and a
                           worker's notification)
  {"ignore": [PATTERN, ...]}
                           from here on, server messages matching one of the patterns are
                           skipped wherever a message is read (asynchronous progress and
                           trace notifications); `{"ignore": []}` stops skipping
  {"sleep": MS}            what is pending goes out, then the driver waits MS milliseconds
                           (messages arriving meanwhile are matched by the next expects)
  {"exit": CODE}           stdin is closed; the server must exit with CODE and send nothing
                           more

Matching: an object pattern matches an object that has every key of the pattern with a
matching value (other keys are ignored); a list pattern matches a list of the same length
element by element; the string "<any>" matches any value and "<absent>" as a key's value
requires the key to be missing; {"<contains>": [P, ...]} matches a list holding, for each P, an
element that matches it (in any order, other elements ignored); {"<regex>": "RE"} matches a
string in which the regular expression RE is found (re.search); everything else must be equal. Ids are written literally
in the transcript, so responses are matched to requests by their `id` values.

Before parsing, `${FIXTURES}` in a line is replaced by the absolute path of the directory
holding the transcript (so `file://${FIXTURES}/x.y` names a fixture file on disk).
"""

import json
import os
import re
import subprocess
import sys
import threading
import time
import queue


def frame(message):
    body = json.dumps(message, ensure_ascii=False).encode("utf-8")
    return b"Content-Length: %d\r\n\r\n" % len(body) + body


def reader(stream, out):
    while True:
        headers = {}
        while True:
            line = stream.readline()
            if not line:
                out.put(None)
                return
            line = line.decode("ascii").rstrip("\r\n")
            if not line:
                break
            key, _, value = line.partition(":")
            headers[key.strip().lower()] = value.strip()
        length = int(headers["content-length"])
        out.put(json.loads(stream.read(length).decode("utf-8")))


def matches(pattern, actual, path="$"):
    """None when `actual` matches `pattern`, else a description of the first mismatch."""
    if pattern == "<any>":
        return None
    if isinstance(pattern, dict) and list(pattern) == ["<regex>"]:
        if not isinstance(actual, str) or not re.search(pattern["<regex>"], actual):
            return f"{path}: expected a string matching {json.dumps(pattern['<regex>'])}, got {json.dumps(actual)}"
        return None
    if isinstance(pattern, dict) and list(pattern) == ["<contains>"]:
        if not isinstance(actual, list):
            return f"{path}: expected a list, got {json.dumps(actual)}"
        for wanted in pattern["<contains>"]:
            if all(matches(wanted, a) for a in actual):
                return f"{path}: no element matches {json.dumps(wanted)}"
        return None
    if isinstance(pattern, dict):
        if not isinstance(actual, dict):
            return f"{path}: expected an object, got {json.dumps(actual)}"
        for key, value in pattern.items():
            if value == "<absent>":
                if key in actual:
                    return f"{path}.{key}: expected no such key, got {json.dumps(actual[key])}"
                continue
            if key not in actual:
                return f"{path}.{key}: missing"
            problem = matches(value, actual[key], f"{path}.{key}")
            if problem:
                return problem
        return None
    if isinstance(pattern, list):
        if not isinstance(actual, list) or len(actual) != len(pattern):
            return f"{path}: expected a list of {len(pattern)}, got {json.dumps(actual)}"
        for i, (p, a) in enumerate(zip(pattern, actual)):
            problem = matches(p, a, f"{path}[{i}]")
            if problem:
                return problem
        return None
    if pattern != actual:
        return f"{path}: expected {json.dumps(pattern)}, got {json.dumps(actual)}"
    return None


def run(binary, transcript):
    fixtures = os.path.dirname(os.path.abspath(transcript))
    steps = []
    with open(transcript, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            line = line.strip()
            if not line or line.startswith("//"):
                continue
            steps.append((number, json.loads(line.replace("${FIXTURES}", fixtures))))
    proc = subprocess.Popen([binary], stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE)
    messages = queue.Queue()
    threading.Thread(target=reader, args=(proc.stdout, messages), daemon=True).start()
    stderr_lines = []
    threading.Thread(target=lambda: stderr_lines.extend(proc.stderr), daemon=True).start()
    pending = b""
    ignored = []

    def next_message(timeout):
        while True:
            message = messages.get(timeout=timeout)
            if message is None or not any(matches(p, message) is None for p in ignored):
                return message

    def receive():
        """The next message not ignored, and None; or None and why there is none."""
        try:
            message = next_message(10)
        except queue.Empty:
            return None, "timed out waiting for a server message"
        if message is None:
            return None, "the server closed its output"
        return message, None

    def flush():
        nonlocal pending
        if pending:
            proc.stdin.write(pending)
            proc.stdin.flush()
            pending = b""

    def fail(number, why):
        proc.kill()
        proc.wait()
        log = b"".join(stderr_lines).decode("utf-8", "replace")
        return f"{transcript}:{number}: {why}\n--- server stderr ---\n{log}"

    for number, step in steps:
        if "send" in step:
            pending += frame(step["send"])
        elif "send_raw" in step:
            pending += step["send_raw"].encode("utf-8")
        elif "ignore" in step:
            ignored = step["ignore"]
        elif "expect_any_order" in step:
            flush()
            wanted = list(step["expect_any_order"])
            while wanted:
                message, why = receive()
                if why:
                    return fail(number, why)
                hit = next((p for p in wanted if matches(p, message) is None), None)
                if hit is None:
                    return fail(number, f"no pattern left matches\n  message: {json.dumps(message, ensure_ascii=False)}")
                wanted.remove(hit)
        elif "expect" in step:
            flush()
            message, why = receive()
            if why:
                return fail(number, why)
            problem = matches(step["expect"], message)
            if problem:
                return fail(number, f"{problem}\n  message: {json.dumps(message, ensure_ascii=False)}")
        elif "sleep" in step:
            flush()
            time.sleep(step["sleep"] / 1000)
        elif "exit" in step:
            flush()
            proc.stdin.close()
            try:
                code = proc.wait(timeout=10)
            except subprocess.TimeoutExpired:
                return fail(number, "the server did not exit")
            try:
                extra = next_message(1)
            except queue.Empty:
                extra = None
            if extra is not None:
                return fail(number, f"unexpected message: {json.dumps(extra)}")
            if code != step["exit"]:
                return fail(number, f"exit code {code}, expected {step['exit']}")
            return None
        else:
            return fail(number, f"unknown step {json.dumps(step)}")
    return fail(len(steps), "the transcript does not end with an exit step")


def main():
    if len(sys.argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    failures = 0
    for transcript in sys.argv[2:]:
        problem = run(sys.argv[1], transcript)
        if problem:
            failures += 1
            print(f"FAIL {problem}")
        else:
            print(f"ok   {os.path.basename(transcript)}")
    print(f"{len(sys.argv) - 2 - failures} of {len(sys.argv) - 2} transcripts passed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
