#!/usr/bin/env python3
"""A process-backend robot that reports events unprompted: one by name at start-up, one by
position 0.2 s later, and then answers every signal (after another event)."""
import json
import sys
import time


def send(message):
    print(json.dumps(message), flush=True)


send({"type": "event", "name": "game_state", "args": {"$phase": "PRODUCTION"}})
time.sleep(0.2)
send({"type": "event", "name": "machine", "args": ["M1", "idle"]})
for line in sys.stdin:
    request = json.loads(line)
    send({"type": "event", "name": "ack", "args": [request["signal"]]})
    send({"type": "reply", "id": request["id"]})
