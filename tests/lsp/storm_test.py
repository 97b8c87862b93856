#!/usr/bin/env python3
"""Fault test: the real yagi-lsp under a scripted storm.

usage: storm_test.py YAGI_LSP SOURCE_DIR [--memory-limit-mb N] [--big-mb N]

Scenarios (each against a fresh server process over stdio):

  storm        an editor-size program (bench/generate_program.py, 2,000 lines), then 1,000
               rapid incremental edits with a hover, a completion and a `$/cancelRequest` for
               some of them interleaved, written without waiting for answers. Every request
               gets exactly one answer (a result, or RequestCancelled for a cancelled one),
               the last published diagnostics carry the last version, and a hover after the
               storm still answers correctly. Peak memory (VmHWM) stays under the limit.
  errors       a document with 10,000 syntax errors (and as many lint warnings): at most
               1,000 diagnostics and a summary are published, hover, completion, folding,
               symbols and formatting answer, peak memory stays under --errors-limit-mb
               (10,000 lines is more than an editor-size program; the linter's findings
               for it dominate).
  big          a 10 MB program: opened, diagnosed, hover and completion answer; its peak
               memory is printed (and bounded by a generous --big-limit-mb).
  disconnect   the client writes a request and goes away (both pipes closed) before the
               answer: the server exits on its own, not killed by SIGPIPE, with code 1.
  exit         every scenario ends with shutdown/exit (disconnect excepted): exit code 0.

--memory-limit-mb 0 disables the memory checks (a sanitizer build's shadow memory makes them
meaningless); the numbers are printed either way. Timeouts here only detect a hang; they are
not performance assertions.
"""

import argparse
import json
import os
import signal
import subprocess
import sys
import threading
import queue
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from run_transcripts import frame, reader  # noqa: E402

REQUEST_CANCELLED = -32800
HANG = float(os.environ.get("YAGI_STORM_HANG_SECONDS", "300"))


class Server:
    def __init__(self, binary):
        self.proc = subprocess.Popen([binary], stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                     stderr=subprocess.PIPE)
        self.messages = queue.Queue()
        threading.Thread(target=reader, args=(self.proc.stdout, self.messages),
                         daemon=True).start()
        self.stderr = []
        threading.Thread(target=lambda: self.stderr.extend(self.proc.stderr),
                         daemon=True).start()
        self.next_id = 1
        self.responses = {}       # id -> message
        self.diagnostics = {}     # uri -> last publishDiagnostics params
        self.notifications = 0

    def send(self, *messages):
        self.proc.stdin.write(b"".join(frame(m) for m in messages))
        self.proc.stdin.flush()

    def request(self, method, params):
        rid = self.next_id
        self.next_id += 1
        return rid, {"jsonrpc": "2.0", "id": rid, "method": method, "params": params}

    def notify(self, method, params):
        return {"jsonrpc": "2.0", "method": method, "params": params}

    def pump(self, until, what):
        """Reads messages until until() holds; fails after HANG seconds."""
        deadline = time.monotonic() + HANG
        while not until():
            left = deadline - time.monotonic()
            if left <= 0:
                fail(f"no {what} within {HANG:.0f} s", self)
            try:
                message = self.messages.get(timeout=left)
            except queue.Empty:
                continue
            if message is None:
                fail(f"the server closed its output while waiting for {what}", self)
            if "id" in message and "method" not in message:
                if message["id"] in self.responses:
                    fail(f"a second answer to request {message['id']}", self)
                self.responses[message["id"]] = message
            elif message.get("method") == "textDocument/publishDiagnostics":
                self.diagnostics[message["params"]["uri"]] = message["params"]
            else:
                self.notifications += 1

    def call(self, method, params):
        rid, message = self.request(method, params)
        self.send(message)
        self.pump(lambda: rid in self.responses, f"answer to {method}")
        return self.responses[rid]

    def initialize(self):
        answer = self.call("initialize", {"processId": os.getpid(), "rootUri": None,
                                          "capabilities": {},
                                          "initializationOptions": {"diagnosticsDelay": 50}})
        if "result" not in answer:
            fail(f"initialize failed: {answer}", self)
        self.send(self.notify("initialized", {}))

    def peak_memory_mb(self):
        with open(f"/proc/{self.proc.pid}/status") as status:
            for line in status:
                if line.startswith("VmHWM:"):
                    return int(line.split()[1]) / 1024.0
        return 0.0

    def shutdown_and_exit(self):
        answer = self.call("shutdown", None)
        if answer.get("result", "missing") is not None:
            fail(f"shutdown answered {answer}", self)
        self.send(self.notify("exit", None))
        try:
            code = self.proc.wait(timeout=HANG)
        except subprocess.TimeoutExpired:
            fail("the server did not exit after `exit`", self)
        if code != 0:
            fail(f"exit code {code} after shutdown/exit", self)


def fail(message, server=None):
    print(f"FAIL: {message}", file=sys.stderr)
    if server is not None:
        if server.proc.poll() is None:
            server.proc.kill()
            server.proc.wait()
        tail = b"".join(server.stderr[-40:]).decode("utf-8", "replace")
        if tail:
            print("--- server stderr (last lines) ---\n" + tail, file=sys.stderr)
    sys.exit(1)


def check_memory(server, limit, label):
    peak = server.peak_memory_mb()
    print(f"{label}: peak memory (VmHWM) {peak:.1f} MB")
    if limit and peak > limit:
        fail(f"{label}: peak memory {peak:.1f} MB over the limit of {limit} MB", server)
    return peak


def generated_program(source_dir, lines, seed=1):
    sys.path.insert(0, os.path.join(source_dir, "bench"))
    from generate_program import generate
    return generate(lines, seed)


def open_document(server, uri, text):
    server.send(server.notify("textDocument/didOpen", {"textDocument": {
        "uri": uri, "languageId": "yagi", "version": 1, "text": text}}))
    server.pump(lambda: uri in server.diagnostics, f"diagnostics of {uri}")
    return server.diagnostics[uri]


def first_fluent(text):
    """(line, character) of the first character of the name of the first fluent."""
    for number, line in enumerate(text.split("\n")):
        if line.startswith("fluent "):
            return number, len("fluent ")
    raise SystemExit("the generated program declares no fluent")


def hover_mentions(answer, name, server, label):
    result = answer.get("result")
    if not result or name not in json.dumps(result["contents"]):
        fail(f"{label}: hover does not name {name}: {answer}", server)


def storm(binary, source_dir, limit):
    text = generated_program(source_dir, 2000)
    uri = "file:///storm/editor.y"
    server = Server(binary)
    server.initialize()
    opened = open_document(server, uri, text)
    line, character = first_fluent(text)
    name = text.split("\n")[line][character:].split("[")[0].split(";")[0].strip()

    # 1,000 edits at the end of the document: a comment line grows and shrinks, and every
    # 25th edit leaves a syntax error behind for a while (an unclosed `if`).
    lines = text.split("\n")
    end_line = len(lines) - 1 if lines[-1] == "" else len(lines)
    if lines[-1] != "":
        fail("the generated program should end with a newline")
    end_line = len(lines) - 1
    requests = {}    # id -> (method, cancelled)
    batch = []
    version = 1
    broken = False
    if_line = 0
    for edit in range(1000):
        version += 1
        if edit % 25 == 0 and not broken:
            change = {"range": {"start": {"line": end_line, "character": 0},
                                "end": {"line": end_line, "character": 0}},
                      "text": "if true then\n"}
            if_line = end_line
            end_line += 1
            broken = True
        elif edit % 25 == 12 and broken:
            change = {"range": {"start": {"line": if_line, "character": 0},
                                "end": {"line": if_line + 1, "character": 0}},
                      "text": ""}
            end_line -= 1
            broken = False
        else:
            change = {"range": {"start": {"line": end_line, "character": 0},
                                "end": {"line": end_line, "character": 0}},
                      "text": "// edit %d\n" % edit}
            end_line += 1
        batch.append(server.notify("textDocument/didChange", {
            "textDocument": {"uri": uri, "version": version}, "contentChanges": [change]}))
        if edit % 3 == 0:
            rid, message = server.request("textDocument/hover", {
                "textDocument": {"uri": uri}, "position": {"line": line, "character": character}})
            batch.append(message)
            requests[rid] = ["hover", False]
        if edit % 5 == 0:
            rid, message = server.request("textDocument/completion", {
                "textDocument": {"uri": uri}, "position": {"line": end_line, "character": 0}})
            batch.append(message)
            requests[rid] = ["completion", False]
            if edit % 10 == 0:   # cancel it at once: it may or may not have run yet
                batch.append(server.notify("$/cancelRequest", {"id": rid}))
                requests[rid][1] = True
        if edit % 7 == 0:        # a cancellation of a request long answered: ignored
            batch.append(server.notify("$/cancelRequest", {"id": 1}))
        if len(batch) >= 40:
            server.send(*batch)
            batch = []
    if broken:
        version += 1
        batch.append(server.notify("textDocument/didChange", {
            "textDocument": {"uri": uri, "version": version}, "contentChanges": [{
                "range": {"start": {"line": if_line, "character": 0},
                          "end": {"line": if_line + 1, "character": 0}}, "text": ""}]}))
    server.send(*batch)
    started = time.monotonic()
    server.pump(lambda: all(rid in server.responses for rid in requests), "storm answers")
    cancelled = 0
    for rid, (method, was_cancelled) in requests.items():
        answer = server.responses[rid]
        if "error" in answer:
            if not was_cancelled or answer["error"].get("code") != REQUEST_CANCELLED:
                fail(f"{method} request {rid} failed: {answer}", server)
            cancelled += 1
        elif method == "hover":
            hover_mentions(answer, name, server, f"hover {rid}")
        elif method == "completion" and answer.get("result") is None:
            fail(f"completion {rid} answered null", server)
    # The final state: diagnostics for the last version, with the errors the program had when
    # it was opened (the edits only added comments at its end).
    server.pump(lambda: server.diagnostics[uri].get("version") == version,
                f"diagnostics of version {version}")
    hover_mentions(server.call("textDocument/hover", {
        "textDocument": {"uri": uri}, "position": {"line": line, "character": character}}),
        name, server, "hover after the storm")
    time.sleep(0.3)   # the debounced full analysis of the last version
    server.call("textDocument/hover", {"textDocument": {"uri": uri},
                                       "position": {"line": 0, "character": 0}})
    final = server.diagnostics[uri]
    if final.get("version") != version:
        fail(f"last diagnostics are for version {final.get('version')}, not {version}", server)
    def errors(params):
        return sorted(json.dumps([d["code"], d["range"]]) for d in params["diagnostics"]
                      if d.get("severity") == 1)
    if errors(final) != errors(opened):
        fail(f"the errors after the storm differ from those at open: {errors(final)[:5]} "
             f"vs {errors(opened)[:5]}", server)
    print(f"storm: 1000 edits, {len(requests)} requests ({cancelled} cancelled in time), "
          f"answered {time.monotonic() - started:.1f} s after the last write")
    check_memory(server, limit, "storm (2,000-line program)")
    server.shutdown_and_exit()


def errors_document(binary, limit):
    # 10,000 lines, each a syntax error of its own: a declaration without its brackets'
    # contents closed, separated by valid statements so recovery has work to do.
    text = "".join(f"fluent f{i}[{{\"a\", \"b\"}};\nf{i} = ;\n" for i in range(5000))
    uri = "file:///storm/errors.y"
    server = Server(binary)
    server.initialize()
    params = open_document(server, uri, text)
    count = len(params["diagnostics"])
    if count == 0:
        fail("no diagnostics for a document with 10,000 syntax errors", server)
    last = params["diagnostics"][-1]
    if count != 1001 or "more diagnostics not shown" not in last["message"]:
        fail(f"expected 1,000 diagnostics and a summary, got {count} ending {last}", server)
    if any(d.get("severity") != 1 for d in params["diagnostics"][:-1]):
        fail("the capped list should hold the errors first", server)
    answer = server.call("textDocument/hover", {"textDocument": {"uri": uri},
                                                 "position": {"line": 2, "character": 8}})
    if "error" in answer:
        fail(f"hover failed on the broken document: {answer}", server)
    for method in ("textDocument/completion", "textDocument/foldingRange",
                   "textDocument/documentSymbol", "textDocument/formatting"):
        extra = {"options": {"tabSize": 2, "insertSpaces": True}} \
            if method.endswith("formatting") else {}
        position = {"position": {"line": 9999, "character": 0}} \
            if method.endswith("completion") else {}
        answer = server.call(method, {"textDocument": {"uri": uri}, **position, **extra})
        if "error" in answer:
            fail(f"{method} failed on the broken document: {answer}", server)
    print(f"errors: {len(text.splitlines())} lines, {count} diagnostics published")
    check_memory(server, limit, "errors (10,000 syntax errors)")
    server.shutdown_and_exit()


def big_document(binary, source_dir, limit, big_mb):
    # One generated program (every name declared once), long enough to reach big_mb.
    sample = generated_program(source_dir, 2000)
    per_line = len(sample.encode("utf-8")) / 2000
    big = generated_program(source_dir, int(big_mb * 1024 * 1024 / per_line * 1.02))
    size = len(big.encode("utf-8"))
    uri = "file:///storm/big.y"
    server = Server(binary)
    server.initialize()
    started = time.monotonic()
    params = open_document(server, uri, big)
    opened = time.monotonic() - started
    line, character = first_fluent(big)
    answer = server.call("textDocument/hover", {"textDocument": {"uri": uri},
                                                 "position": {"line": line,
                                                              "character": character}})
    if not answer.get("result"):
        fail(f"hover on the big document answered {answer}", server)
    answer = server.call("textDocument/completion", {"textDocument": {"uri": uri},
                                                      "position": {"line": 10, "character": 0}})
    if "error" in answer:
        fail(f"completion on the big document failed: {answer}", server)
    lines = big.count("\n")
    print(f"big: {size / 1e6:.1f} MB, {lines} lines, {len(params['diagnostics'])} diagnostics, "
          f"opened and diagnosed in {opened:.1f} s")
    check_memory(server, limit, f"big ({size / 1e6:.1f} MB document)")
    server.shutdown_and_exit()


def disconnect(binary):
    text = "fluent f[{\"a\"}];\nf = {\"a\"};\n"
    uri = "file:///storm/gone.y"
    server = Server(binary)
    server.initialize()
    open_document(server, uri, text)
    rid, hover = server.request("textDocument/hover", {"textDocument": {"uri": uri},
                                                        "position": {"line": 0, "character": 8}})
    server.send(hover)
    # The client dies: it reads nothing more and both pipes go away.
    server.proc.stdin.close()
    server.proc.stdout.close()
    try:
        code = server.proc.wait(timeout=HANG)
    except subprocess.TimeoutExpired:
        fail("the server did not exit after its client went away", server)
    if code < 0:
        fail(f"the server was killed by signal {signal.Signals(-code).name} "
             "after its client went away", server)
    if code != 1:
        fail(f"exit code {code} after the client went away (expected 1)", server)
    print("disconnect: the server exited with code 1")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("binary")
    parser.add_argument("source_dir")
    parser.add_argument("--memory-limit-mb", type=float, default=50)
    parser.add_argument("--errors-limit-mb", type=float, default=100)
    parser.add_argument("--big-mb", type=float, default=10)
    parser.add_argument("--big-limit-mb", type=float, default=1536)
    parser.add_argument("--only", action="append",
                        choices=["storm", "errors", "big", "disconnect"])
    args = parser.parse_args()
    only = args.only or ["storm", "errors", "big", "disconnect"]
    big_limit = args.big_limit_mb if args.memory_limit_mb else 0
    if "storm" in only:
        storm(args.binary, args.source_dir, args.memory_limit_mb)
    if "errors" in only:
        errors_document(args.binary, args.errors_limit_mb if args.memory_limit_mb else 0)
    if "big" in only:
        big_document(args.binary, args.source_dir, big_limit, args.big_mb)
    if "disconnect" in only:
        disconnect(args.binary)
    print("ok")


if __name__ == "__main__":
    main()
