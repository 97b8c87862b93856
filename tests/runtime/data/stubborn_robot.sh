#!/bin/sh
# A process-backend robot that ignores end of input and SIGTERM: only SIGKILL stops it. With
# an argument, writes its process id to that file first.
trap '' TERM
if [ -n "$1" ]; then echo $$ > "$1"; fi
while :; do sleep 1; done
