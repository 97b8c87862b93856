#!/bin/sh
# A process-backend robot that reads requests and never answers; exits at end of input.
while read -r line; do :; done
