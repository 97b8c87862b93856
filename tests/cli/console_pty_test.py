#!/usr/bin/env python3
"""`yagi console` on a pseudo terminal: the libedit line editor shows the prompts, recalls
the previous line with the up arrow, drops a half-typed input on Ctrl-C, saves the history,
and leaves with exit 0 on Ctrl-D.

Usage: console_pty_test.py YAGI_BINARY TMP_DIR (prints what failed; exit 1 on a failure)
"""

import os
import pty
import select
import sys
import time

UP = b"\x1b[A"
CTRL_C = b"\x03"
CTRL_D = b"\x04"


class Terminal:
    def __init__(self, argv, cwd, env):
        self.pid, self.fd = pty.fork()
        if self.pid == 0:  # the child: the console on the terminal's slave side
            os.chdir(cwd)
            os.execve(argv[0], argv, env)
        self.seen = b""  # everything the terminal showed
        self.mark = 0  # expect() looks after this offset

    def send(self, data):
        # A person types after the prompt is there, when the editor has set up the terminal;
        # bytes sent earlier would be echoed by the terminal itself as well.
        time.sleep(0.3)
        os.write(self.fd, data)

    def expect(self, text, timeout=15.0):
        """Waits until `text` appears after the previous match; False on a timeout."""
        needle = text.encode()
        deadline = time.monotonic() + timeout
        while True:
            at = self.seen.find(needle, self.mark)
            if at >= 0:
                self.mark = at + len(needle)
                return True
            left = deadline - time.monotonic()
            if left <= 0:
                return False
            ready, _, _ = select.select([self.fd], [], [], left)
            if ready:
                try:
                    chunk = os.read(self.fd, 4096)
                except OSError:  # the child closed the terminal
                    chunk = b""
                if not chunk:
                    return self.seen.find(needle, self.mark) >= 0
                self.seen += chunk

    def wait(self, timeout=15.0):
        """The exit status, or None if the child is still running after `timeout`."""
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            pid, status = os.waitpid(self.pid, os.WNOHANG)
            if pid == self.pid:
                return os.waitstatus_to_exitcode(status)
            try:  # keep draining, so the child never blocks on a full terminal
                ready, _, _ = select.select([self.fd], [], [], 0.1)
                if ready:
                    self.seen += os.read(self.fd, 4096)
            except OSError:
                time.sleep(0.1)
        return None


def main():
    yagi, tmp = sys.argv[1], sys.argv[2]
    history = os.path.join(tmp, "pty_history")
    env = dict(os.environ, TERM="xterm", HOME=tmp, YAGI_HISTORY=history)
    term = Terminal([yagi, "console", "--choice", "first", "--seed", "1"], tmp, env)
    failures = []

    def check(what, ok):
        if not ok:
            failures.append(what)

    check("banner", term.expect("yagi console (seed 1, choice first, backend console)"))
    check("first prompt", term.expect("yagi> "))
    term.send(b'fluent f[String];\r')
    check("prompt after a declaration", term.expect("yagi> "))
    term.send(b'f = {"a"};\r')
    check("prompt after a statement", term.expect("yagi> "))
    term.send(b"f;\r")
    check("query output", term.expect('f = {<"a">};'))
    check("prompt after the query", term.expect("yagi> "))
    # The up arrow recalls `f;`; Enter runs it again.
    term.send(UP)
    check("up arrow shows the previous line", term.expect("f;"))
    term.send(b"\r")
    check("recalled line ran", term.expect('f = {<"a">};'))
    check("prompt after the recalled line", term.expect("yagi> "))
    # An open construct asks for more; Ctrl-C drops it, so `end proc` alone is an error.
    term.send(b"proc p()\r")
    check("continuation prompt", term.expect("  ... "))
    term.send(CTRL_C)
    check("prompt after Ctrl-C", term.expect("yagi> "))
    term.send(b"end proc\r")
    check("the dropped input is gone", term.expect("unexpected `end proc`"))
    check("prompt after the error", term.expect("yagi> "))
    term.send(CTRL_D)
    status = term.wait()
    check("exit 0 on Ctrl-D (got %r)" % status, status == 0)
    try:
        with open(history, encoding="utf-8", errors="replace") as saved:
            check("history saved", "f;" in saved.read())
    except OSError as error:
        check("history saved (%s)" % error, False)

    for what in failures:
        print("FAIL (pty): " + what)
    if failures:
        print("terminal showed:\n" + term.seen.decode("utf-8", "replace"))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
