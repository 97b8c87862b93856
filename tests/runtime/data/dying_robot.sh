#!/bin/sh
# A process-backend robot that reads one request and dies without replying.
read -r line
exit 3
