#!/usr/bin/env python3
"""Fault tests of `yagi run` with a `process:` robot and `--db`.

usage: faults_test.py YAGI SOURCE_DIR

A robot that never answers (times out), answers garbage, or dies makes the action fail with
a clear message, exit status 1, and the database holds exactly the effects of the actions
completed before it. A run stopped by SIGTERM or SIGINT (also while the robot is slow to
answer) stops at the next step with "cancelled" and leaves the database at the last completed
action; a run killed with SIGKILL leaves it at the last completed commit (one action behind
the trace at most). The database is checked with SQLite itself (`PRAGMA integrity_check`,
then the tables), the trace (`--trace`, one line per executed action) says which actions
completed.
"""

import json
import os
import signal
import sqlite3
import subprocess
import sys
import tempfile
import time

YAGI = os.path.abspath(sys.argv[1])
SOURCE = os.path.abspath(sys.argv[2])
DATA = os.path.join(SOURCE, "tests", "runtime", "data")
HANG = 120  # seconds: only to detect a hang

failures = 0


def check(condition, what, detail=""):
    global failures
    if condition:
        print(f"ok   {what}")
    else:
        failures += 1
        print(f"FAIL {what}" + (f": {detail}" if detail else ""))


PROGRAM = """\
fact Items[{"i1", ..., "i60"}];
fluent done[{"i1", ..., "i60"}];
fluent last[String];

action work($i) external ($ack)
effect:
  done += <$i>;
  last = {<$ack>};
signal: "work " + $i;
end action

Items = {<_>};
foreach <$i> in Items do
  work($i);
end for
"""

# Answers every signal after DELAY seconds (so a run takes a while); after DIE_AFTER replies
# it stops answering (SILENT) or exits (DIE); its acknowledgement echoes the signal.
ROBOT = """\
import json, os, sys, time
delay = float(os.environ.get("ROBOT_DELAY", "0.05"))
stop_after = int(os.environ.get("ROBOT_STOP_AFTER", "-1"))
mode = os.environ.get("ROBOT_MODE", "")
answered = 0
for line in sys.stdin:
    request = json.loads(line)
    if answered == stop_after:
        if mode == "die":
            sys.exit(4)
        if mode == "garbage":
            print("<html>502 Bad Gateway</html>", flush=True)
            continue
        if mode == "silent":
            continue
    time.sleep(delay)
    print(json.dumps({"type": "reply", "id": request["id"],
                      "bindings": {"$ack": "ok " + request["signal"]}}), flush=True)
    answered += 1
"""


def db_state(path):
    """(integrity, done values, last values) read with SQLite, as any reader would."""
    connection = sqlite3.connect(f"file:{path}?mode=ro", uri=True)
    try:
        integrity = connection.execute("PRAGMA integrity_check").fetchone()[0]
        tables = dict(connection.execute("SELECT name, table_name FROM yagi_relations"))
        done = sorted(r[0] for r in connection.execute(f'SELECT c1 FROM "{tables["done"]}"'))
        last = sorted(r[0] for r in connection.execute(f'SELECT c1 FROM "{tables["last"]}"'))
        return integrity, done, last
    finally:
        connection.close()


def trace_items(path):
    items = []
    if os.path.exists(path):
        with open(path) as f:
            for line in f:
                if line.endswith("\n"):  # a line still being written does not count
                    items.append(json.loads(line)["args"][0])
    return items


class Run:
    def __init__(self, tmp, name, backend_options="", env=None):
        self.db = os.path.join(tmp, name + ".db")
        self.trace = os.path.join(tmp, name + ".trace.jsonl")
        self.stderr_path = os.path.join(tmp, name + ".stderr")
        robot = os.path.join(tmp, "robot.py")
        environment = dict(os.environ, **(env or {}))
        with open(self.stderr_path, "wb") as stderr:
            self.proc = subprocess.Popen(
                [YAGI, "run", os.path.join(tmp, "count.y"), "--seed", "1", "--choice", "first",
                 "--db", self.db, "--trace", self.trace,
                 "--backend", f"process{backend_options}:{sys.executable} {robot}"],
                stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=stderr,
                env=environment)

    def wait_for_trace(self, count):
        deadline = time.monotonic() + HANG
        while len(trace_items(self.trace)) < count:
            if self.proc.poll() is not None or time.monotonic() > deadline:
                return False
            time.sleep(0.02)
        return True

    def finish(self):
        try:
            code = self.proc.wait(timeout=HANG)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            code = self.proc.wait()
            code = f"hung (killed): {code}"
        with open(self.stderr_path, encoding="utf-8", errors="replace") as f:
            self.stderr = f.read()
        return code


def robot_failure(tmp, name, mode, expected_message, options=""):
    run = Run(tmp, name, options, {"ROBOT_MODE": mode, "ROBOT_STOP_AFTER": "5",
                                   "ROBOT_DELAY": "0"})
    code = run.finish()
    check(code == 1, f"{name}: exit status 1", f"got {code}; stderr: {run.stderr[-800:]}")
    check(expected_message in run.stderr, f"{name}: the failure says why",
          f"expected {expected_message!r} in: {run.stderr[-800:]}")
    check("work(" in run.stderr or "work " in run.stderr, f"{name}: the failure names the action",
          run.stderr[-800:])
    integrity, done, last = db_state(run.db)
    traced = trace_items(run.trace)
    check(integrity == "ok", f"{name}: database integrity", integrity)
    check(len(traced) == 5 and done == sorted(traced),
          f"{name}: the database holds exactly the 5 completed actions",
          f"done={done} trace={traced}")
    check(last == ["ok work " + traced[-1]] if traced else False,
          f"{name}: ... and the last one's binding", f"last={last}")


def stopped_by_signal(tmp, name, sig, options="", env=None, after=8):
    run = Run(tmp, name, options, env)
    started = run.wait_for_trace(after)
    check(started, f"{name}: the run got going", run.stderr_path)
    run.proc.send_signal(sig)
    sent = time.monotonic()
    code = run.finish()
    took = time.monotonic() - sent
    traced = trace_items(run.trace)
    if sig == signal.SIGKILL:
        check(code == -signal.SIGKILL, f"{name}: killed", f"got {code}")
    else:
        check(code == 1, f"{name}: exit status 1", f"got {code}; stderr: {run.stderr[-800:]}")
        check("cancelled" in run.stderr, f"{name}: the failure says cancelled",
              run.stderr[-800:])
    integrity, done, last = db_state(run.db)
    check(integrity == "ok", f"{name}: database integrity", integrity)
    if sig == signal.SIGKILL:
        # The trace line of an action is written before its commit: the database may be one
        # action behind the trace, never ahead, never in between.
        ok = done == sorted(traced) or done == sorted(traced[:-1])
        check(ok, f"{name}: the database is the trace or one action behind it",
              f"done={done} trace={traced}")
    else:
        check(done == sorted(traced) and len(traced) < 60,
              f"{name}: the database holds exactly the completed actions",
              f"done={done} trace={traced}")
    return took


def main():
    with tempfile.TemporaryDirectory(prefix="yagi-faults-") as tmp:
        with open(os.path.join(tmp, "count.y"), "w") as f:
            f.write(PROGRAM)
        with open(os.path.join(tmp, "robot.py"), "w") as f:
            f.write(ROBOT)

        # A complete run first: the program and the robot work.
        run = Run(tmp, "complete", env={"ROBOT_DELAY": "0"})
        code = run.finish()
        check(code == 0, "complete run: exit status 0", run.stderr[-800:])
        integrity, done, _ = db_state(run.db)
        check(integrity == "ok" and len(done) == 60, "complete run: 60 actions in the database",
              f"{integrity} {len(done)}")

        robot_failure(tmp, "timeout", "silent",
                      "process: no reply to signal #6 ('work i14') within 0.5 s",
                      "[timeout=0.5]")
        robot_failure(tmp, "garbage", "garbage",
                      "process: bad line from robot while waiting for the reply to signal #6 "
                      "('work i14'): '<html>502 Bad Gateway</html>'")
        robot_failure(tmp, "crash", "die",
                      "exited (exit status 4) before replying to signal #6 ('work i14')")

        stopped_by_signal(tmp, "sigterm", signal.SIGTERM)
        stopped_by_signal(tmp, "sigint", signal.SIGINT)
        stopped_by_signal(tmp, "sigkill", signal.SIGKILL)
        # Interrupted while waiting for a robot that no longer answers (timeout 60 s): the
        # run does not wait for the timeout, it stops at once, cancelled.
        took = stopped_by_signal(tmp, "sigint-while-waiting", signal.SIGINT, "[timeout=60]",
                                 {"ROBOT_MODE": "silent", "ROBOT_STOP_AFTER": "3",
                                  "ROBOT_DELAY": "0"}, after=3)
        check(took < 30, "sigint-while-waiting: stopped without waiting for the robot's "
              "timeout", f"took {took:.1f} s")

    if failures:
        print(f"{failures} check(s) failed")
        sys.exit(1)
    print("all fault checks passed")


if __name__ == "__main__":
    main()
