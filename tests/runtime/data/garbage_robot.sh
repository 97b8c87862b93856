#!/bin/sh
# A process-backend robot that answers with a line that is not JSON, then with valid JSON
# that is not a protocol message.
read -r line
echo 'this is not json'
read -r line
echo '{"type": "telemetry", "battery": 12}'
while read -r line; do :; done
