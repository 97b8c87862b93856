#!/bin/sh
# A process-backend robot that answers signal #1 only after 1.8 s (later than the test's
# timeout), then signal #2 at once.
read -r line
sleep 1.8
echo '{"type": "reply", "id": 1, "bindings": {"$v": "late"}}'
read -r line
echo '{"type": "reply", "id": 2, "bindings": {"$v": "second"}}'
while read -r line; do :; done
