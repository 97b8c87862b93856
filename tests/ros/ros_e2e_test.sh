#!/usr/bin/env bash
# The ROS 1 system interface end to end (docs/ros.md): a private rosmaster on a free loopback
# port, the mock robot of samples/ros/, and `yagi run --backend ros:…`.
#
#   * without a master, start-up fails at once with a clear message (no hang);
#   * the delivery sample runs to the end: its final state and what the mock robot saw (the
#     mock's log) are checked;
#   * each way the robot can misbehave fails the action with a clear message, in bounded
#     time: a service that does not exist, a reply that never comes, a reply without the
#     bound key, a reply that is not JSON, a value that is not a number, a service that does
#     not answer in time, a service that answers success = false, a reply topic published
#     with another message type, a signal no rule matches, a setting action whose rule binds
#     nothing;
#   * a bad mapping is reported with the key, and `plugin:PATH.so:MAPPING` works too.
#
# Where ROS is missing (the plug-in not built, no rosmaster, no rospy) the test exits 77,
# which CTest reports as skipped (SKIP_RETURN_CODE), saying what is missing.
#
# Usage: ros_e2e_test.sh YAGI_BINARY SOURCE_DIR PLUGIN_OR_EMPTY
set -uo pipefail
. "$(dirname "$0")/../lib/harness.sh"
yagi="$(absolute "$1")"
src="$2"
plugin="${3:-}"

skip() { echo "SKIPPED: $*"; exit 77; }
[ -n "$plugin" ] && [ -f "$plugin" ] ||
  skip "the ROS plug-in is not built (install the ROS development packages, docs/ros.md)"
command -v rosmaster >/dev/null || skip "rosmaster not found (Debian: python3-rosmaster)"
python=""
for candidate in python3 /usr/bin/python3; do
  if "$candidate" -c 'import rospy, std_msgs.msg, std_srvs.srv, geometry_msgs.msg' 2>/dev/null
  then
    python="$candidate"
    break
  fi
done
[ -n "$python" ] || skip "no Python with rospy and the message modules (Debian: python3-rospy" \
  "python3-std-msgs python3-std-srvs python3-geometry-msgs)"

harness_setup
cd "$src" || exit 1
pids=()
cleanup() {
  for pid in "${pids[@]}"; do kill -TERM -- "-$pid" 2>/dev/null || kill -TERM "$pid" 2>/dev/null; done
  sleep 0.3
  for pid in "${pids[@]}"; do kill -KILL -- "-$pid" 2>/dev/null || kill -KILL "$pid" 2>/dev/null; done
  rm -rf "$tmp"
}
trap cleanup EXIT
trap 'exit 1' INT TERM

# A free loopback port, for this test only.
port="$("$python" -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')"
export ROS_MASTER_URI="http://127.0.0.1:$port"
export ROS_IP=127.0.0.1
unset ROS_HOSTNAME
export ROS_HOME="$tmp/ros_home"
export ROS_LOG_DIR="$tmp/ros_log"

# run NAME EXPECTED_EXIT ARGS...: yagi with a time limit, stdin from /dev/null.
harness_cmd=("$yagi")
run() { harness_run "$@" </dev/null; }
# within NAME SECONDS START: the run that started at START (seconds) took at most SECONDS.
within() {
  local took=$(($(date +%s) - $3))
  if [ "$took" -le "$2" ]; then ok; else fail "$1: took $took s, more than $2 s"; fi
}

# --- no master ---------------------------------------------------------------------------
start=$(date +%s)
run "no master" 2 run samples/ros/delivery.y --backend ros:samples/ros/delivery.ros.json
contains "no master" "$err" "ros: no ROS master at http://127.0.0.1:$port"
contains "no master: says what to do" "$err" "start one with roscore or rosmaster"
within "no master" 10 "$start"

# --- a bad mapping (start-up error naming the key) ---------------------------------------
printf '{"signals": [{"match": "x", "publish": {"topic": "/t", "type": "std_msgs/Text"}}]}\n' \
  >"$tmp/bad.ros.json"
run "bad mapping" 2 run samples/hello.y --backend "ros:$tmp/bad.ros.json"
contains "bad mapping" "$err" "ros: $tmp/bad.ros.json: signals[0].publish.type: unsupported message type 'std_msgs/Text'"

# --- the master and the mock robot ---------------------------------------------------------
setsid rosmaster --core -p "$port" >"$tmp/master.out" 2>&1 &
pids+=($!)
disown $!  # killed by cleanup; no job-control report
for _ in $(seq 100); do
  "$python" -c "import socket; socket.create_connection(('127.0.0.1', $port), 0.2)" 2>/dev/null && break
  sleep 0.1
done
log="$tmp/mock.log"
setsid "$python" samples/ros/mock_robot.py --log "$log" >"$tmp/mock.out" 2>&1 &
pids+=($!)
disown $!
for _ in $(seq 150); do
  grep -qx ready "$log" 2>/dev/null && break
  sleep 0.1
done
if ! grep -qx ready "$log" 2>/dev/null; then
  fail "the mock robot did not start: $(tail -5 "$tmp/mock.out" "$tmp/master.out")"
  harness_summary
  exit 1
fi

# --- the delivery sample -----------------------------------------------------------------
start=$(date +%s)
run "delivery sample" 0 run samples/ros/delivery.y --backend ros:samples/ros/delivery.ros.json \
  --seed 1 --print-state --timeout 60
within "delivery sample" 60 "$start"
contains "delivered" "$out" 'delivered = {<"coffee", "office">, <"tea", "lab">};'
contains "back at the dock" "$out" 'at = {<"dock">};'
contains "battery from the service's JSON" "$out" 'battery = {<"87">};'
contains "bump event (geometry_msgs/Point)" "$out" 'bumps = {<"1.5", "-0.5">};'
contains "no order left" "$out" 'orders = {};'
contains "shift over event (std_msgs/Empty)" "$out" 'shift_over = {<>};'
seen="$(cat "$log")"
for line in battery "goal 2 3.5" "goal -3 2" "goal 0 0" "say Here is your coffee" \
  "say Here is your tea" dock "shift over"; do
  grep -qxF -- "$line" <<<"$seen" && ok || fail "the mock robot never saw '$line'; it saw: $seen"
done
[ "$(grep -c '^goal ' <<<"$seen")" -eq 3 ] && ok || fail "not three goals: $seen"
[ "$(tail -n 1 <<<"$seen")" = dock ] && ok || fail "docking was not the last request: $seen"

# --- failures: each fails the action with a clear message, in bounded time ----------------
failing() { # NAME PROC SECONDS MESSAGE
  local start
  start=$(date +%s)
  run "$1" 1 run tests/ros/data/failures.y --proc "$2" --backend ros:tests/ros/data/failures.ros.json
  contains "$1" "$err" "$4"
  within "$1" "$3" "$start"
}
run "a good goal" 0 run tests/ros/data/failures.y --proc good \
  --backend ros:tests/ros/data/failures.ros.json --print-state
contains "a good goal" "$out" 'arrived = {<"kitchen">};'
failing "missing service" missing_service 10 \
  "ros: service /robot/no_such_service (signal 'missing', signals[0].call) does not exist"
failing "reply timeout" lost_goal 10 \
  "ros: no message on /robot/arrived within 1 s after signal 'goto 99 0' (signals[1].reply)"
failing "reply without the key" missing_key 10 \
  "ros: malformed reply on /robot/arrived to signal 'goto 98 0': \$where from 'data.room': field 'data' has no key 'room'"
failing "reply not JSON" not_json 10 \
  "ros: malformed reply on /robot/arrived to signal 'goto 97 0': \$where from 'data.room': field 'data' is not JSON"
failing "not a number" bad_number 10 \
  "ros: signal 'goto north 0' (signals[1].publish): field 'x' of geometry_msgs/Pose2D: 'north' is not a number"
failing "service timeout" slow_service 10 \
  "ros: service /robot/slow (signal 'slow', signals[2].call) did not answer within 1 s"
failing "service refuses" refused 10 \
  "ros: service /robot/refuse (signal 'refuse', signals[3].call) answered success = false: the dock is blocked"
failing "no rule matches" unmatched 10 "ros: no rule of the mapping matches signal 'fly'"
failing "reply of another type" wrong_type 10 \
  "ros: no message on /robot/shift_over within 1 s after signal 'wrong type' (signals[4].reply); the topic is published as std_msgs/Empty, not std_msgs/String"
failing "rule binds nothing" unbound 10 \
  "ros: signals[5] (matching 'say hello') binds no \$v for the setting action unbound"
grep -qx "goal 97 0" "$log" && grep -qx slow "$log" && ok ||
  fail "the mock robot did not see the failing requests: $(cat "$log")"

# --- the same plug-in through plugin:PATH.so:MAPPING -------------------------------------
run "plugin: spec" 0 run tests/ros/data/failures.y --proc good \
  --backend "plugin:$plugin:tests/ros/data/failures.ros.json" --print-state
contains "plugin: spec" "$out" 'arrived = {<"kitchen">};'

harness_summary
