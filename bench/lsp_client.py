#!/usr/bin/env python3
"""A scripted LSP client that times yagi-lsp on one (large) program.

usage: lsp_client.py YAGI_LSP PROGRAM.y [--runs N] [--json]

It opens PROGRAM.y (by its file:// URI, so includes and the lint configuration resolve as in
an editor) and measures, from the moment the request or notification is written to the moment
its answer is read:

  change -> syntax diagnostics   didChange until the publishDiagnostics of that version, with
                                 the debounce on: a `(` typed at the end of a statement in a
                                 procedure body (a syntax error, published at once), the next
                                 change removes it (published at once too); the analysis is
                                 pushed out of the way by a long diagnosticsDelay
  change -> full diagnostics     diagnosticsDelay 0 (a second server) and a space typed and
                                 removed: the full analysis (load, resolve, check, lint) of the
                                 whole program before the publication
  hover / definition / completion  at identifiers of the program, the analysis current
  formatting                     the whole document

Latencies are printed as p50 / p95 / max in ms; the server's peak resident memory (VmHWM) is
read from /proc at the end of each phase.
"""

import argparse
import json
import os
import random
import re
import subprocess
import sys
import time


class Server:
    def __init__(self, binary, options):
        self.proc = subprocess.Popen([binary], stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                     stderr=subprocess.DEVNULL)
        self.next_id = 0
        self.request("initialize", {"processId": os.getpid(), "rootUri": None,
                                    "capabilities": {}, "initializationOptions": options})
        self.notify("initialized", {})

    def send(self, message):
        body = json.dumps(message).encode("utf-8")
        self.proc.stdin.write(b"Content-Length: %d\r\n\r\n" % len(body) + body)
        self.proc.stdin.flush()

    def read(self):
        length = None
        while True:
            line = self.proc.stdout.readline()
            if not line:
                raise RuntimeError("the server closed its output")
            line = line.strip()
            if not line:
                break
            key, _, value = line.decode("ascii").partition(":")
            if key.lower() == "content-length":
                length = int(value)
        return json.loads(self.proc.stdout.read(length))

    def notify(self, method, params):
        self.send({"jsonrpc": "2.0", "method": method, "params": params})

    def request(self, method, params):
        self.next_id += 1
        self.send({"jsonrpc": "2.0", "id": self.next_id, "method": method, "params": params})
        while True:
            message = self.read()
            if message.get("id") == self.next_id:
                if "error" in message:
                    raise RuntimeError(f"{method}: {message['error']}")
                return message.get("result")

    def wait_diagnostics(self, uri, version):
        while True:
            message = self.read()
            if (message.get("method") == "textDocument/publishDiagnostics"
                    and message["params"]["uri"] == uri
                    and message["params"].get("version") == version):
                return message["params"]["diagnostics"]

    def peak_memory_mb(self):
        with open(f"/proc/{self.proc.pid}/status") as f:
            for line in f:
                if line.startswith("VmHWM:"):
                    return int(line.split()[1]) / 1024
        return float("nan")

    def close(self):
        self.request("shutdown", None)
        self.notify("exit", None)
        self.proc.wait(timeout=30)


def summary(samples):
    s = sorted(samples)
    def pick(q):
        return s[min(len(s) - 1, int(round(q * (len(s) - 1))))]
    return {"runs": len(s), "p50_ms": round(pick(0.5), 3), "p95_ms": round(pick(0.95), 3),
            "max_ms": round(s[-1], 3)}


def timed(action):
    start = time.perf_counter()
    result = action()
    return (time.perf_counter() - start) * 1000, result


def editing_points(lines):
    """Line numbers inside procedure bodies (indented statements), where typing happens."""
    return [i for i, line in enumerate(lines) if line.startswith("    ") and line.strip()
            and not line.strip().startswith(("//", "/*", "*"))]


def identifier_points(lines, names):
    points = []
    for i, line in enumerate(lines):
        for m in re.finditer(r"[A-Za-z_][A-Za-z0-9_]*", line):
            if m.group(0) in names:
                points.append((i, m.start() + 1))
    return points


def measure_changes(server, uri, lines, runs, rng, typed):
    """Types `typed` at the end of a random statement line and removes it again, timing each
    change until the first publication of its version. Returns (samples, publications)."""
    samples, publications, version = [], [], 1
    points = editing_points(lines)
    for _ in range(runs):
        line = rng.choice(points)
        column = len(lines[line])
        for text, end in ((typed, column), ("", column + len(typed))):
            version += 1
            change = {"range": {"start": {"line": line, "character": column},
                                "end": {"line": line, "character": end}}, "text": text}
            def act():
                server.notify("textDocument/didChange", {
                    "textDocument": {"uri": uri, "version": version}, "contentChanges": [change]})
                return server.wait_diagnostics(uri, version)
            ms, published = timed(act)
            samples.append(ms)
            publications.append(published)
    return samples, publications, version


def syntax_codes(diagnostics):
    return [d["code"] for d in diagnostics if d["code"] in ("E001", "E002", "E003", "E004", "E005")]


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("binary")
    parser.add_argument("program")
    parser.add_argument("--runs", type=int, default=50)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    path = os.path.abspath(args.program)
    uri = "file://" + path
    text = open(path, encoding="utf-8").read()
    lines = text.split("\n")
    names = set(re.findall(r"^\s*(?:fluent|fact|action|proc|exogenous-event)\s+([A-Za-z_]\w*)",
                           text, re.M))
    rng = random.Random(1)
    results = {"lines": len(lines) - 1, "bytes": len(text.encode("utf-8"))}

    # Phase 1: the debounce on; requests against a current analysis.
    server = Server(args.binary, {"diagnosticsDelay": 3000})
    open_ms, _ = timed(lambda: (server.notify("textDocument/didOpen", {"textDocument": {
        "uri": uri, "languageId": "yagi", "version": 1, "text": text}}),
        server.wait_diagnostics(uri, 1)))
    results["open_to_diagnostics_ms"] = round(open_ms, 1)
    samples, publications, version = measure_changes(server, uri, lines, args.runs, rng, "(")
    # Every insertion must have been published with its syntax error, every removal without.
    for i, published in enumerate(publications):
        if bool(syntax_codes(published)) != (i % 2 == 0):
            raise RuntimeError(f"change {i}: unexpected publication {syntax_codes(published)}")
    results["change_to_syntax_diagnostics"] = summary(samples)
    server.wait_diagnostics(uri, version)  # the debounced analysis of the last change
    points = identifier_points(lines, names)
    for method, key in (("textDocument/hover", "hover"), ("textDocument/definition", "definition"),
                        ("textDocument/completion", "completion")):
        samples = []
        for _ in range(args.runs * 4):
            line, character = rng.choice(points)
            params = {"textDocument": {"uri": uri},
                      "position": {"line": line, "character": character}}
            ms, _ = timed(lambda: server.request(method, params))
            samples.append(ms)
        results[key] = summary(samples)
    samples = []
    for _ in range(max(3, args.runs // 10)):
        ms, _ = timed(lambda: server.request("textDocument/formatting", {
            "textDocument": {"uri": uri}, "options": {"tabSize": 2, "insertSpaces": True}}))
        samples.append(ms)
    results["formatting"] = summary(samples)
    results["peak_memory_mb"] = round(server.peak_memory_mb(), 1)
    server.close()

    # Phase 2: no debounce, so each change waits for the full analysis.
    server = Server(args.binary, {"diagnosticsDelay": 0})
    server.notify("textDocument/didOpen", {"textDocument": {
        "uri": uri, "languageId": "yagi", "version": 1, "text": text}})
    server.wait_diagnostics(uri, 1)
    samples, _, _ = measure_changes(server, uri, lines, max(5, args.runs // 2), rng, " ")
    results["change_to_full_diagnostics"] = summary(samples)
    results["peak_memory_mb_synchronous"] = round(server.peak_memory_mb(), 1)
    server.close()

    if args.json:
        print(json.dumps(results, indent=2))
        return 0
    print(f"program: {results['lines']} lines, {results['bytes']} bytes; "
          f"open -> diagnostics {results['open_to_diagnostics_ms']} ms")
    for key, value in results.items():
        if isinstance(value, dict):
            print(f"{key:32} p50 {value['p50_ms']:9.3f} ms  p95 {value['p95_ms']:9.3f} ms  "
                  f"max {value['max_ms']:9.3f} ms  ({value['runs']} runs)")
    print(f"peak memory: {results['peak_memory_mb']} MB (debounced), "
          f"{results['peak_memory_mb_synchronous']} MB (synchronous)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
