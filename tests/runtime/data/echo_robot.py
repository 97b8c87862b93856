#!/usr/bin/env python3
"""A process-backend robot for the tests: answers every signal, binding each external
variable to "<signal>/<variable>". The signal "fail" gets an error reply, and "echo" binds
$request to the request line exactly as received. Exits at end of input."""
import json
import sys

for line in sys.stdin:
    request = json.loads(line)
    reply = {"type": "reply", "id": request["id"]}
    signal = request["signal"]
    if signal == "fail":
        reply["error"] = "gripper jammed"
    elif signal == "echo":
        reply["bindings"] = {"$request": line.rstrip("\n")}
    else:
        reply["bindings"] = {v: signal + "/" + v for v in request["externals"]}
    print(json.dumps(reply), flush=True)
