#!/usr/bin/env bash
# launch/bringup.launch refuses, before any node starts, sim:=false without hardware:= and a
# hardware:= driver with sim:=true: roslaunch exits non-zero with a message that says what to
# pass. The launch is resolved as roslaunch resolves it for a start (`roslaunch --nodes` loads
# the whole file, substitutions included, and lists the nodes instead of starting them).
# usage: bringup_launch_refusals_test.sh SOURCE_DIR
set -uo pipefail
src=$1
export PATH=/usr/bin:/bin:$PATH
export ROS_PACKAGE_PATH="$src${ROS_PACKAGE_PATH:+:$ROS_PACKAGE_PATH}"
launch="$src/launch/bringup.launch"
tree="$src/test/integration/executor_long_move.xml"
failures=0

# expect_refused NAME EXPECTED_TEXT ARGS...: roslaunch must exit non-zero, print EXPECTED_TEXT
# and list no node.
expect_refused() {
  local name=$1 expected=$2
  shift 2
  local out status
  out=$(roslaunch --nodes "$launch" tree:="$tree" "$@" 2>&1)
  status=$?
  if [ $status -eq 0 ]; then
    echo "FAIL $name: roslaunch accepted $*; it listed: $out"
    failures=$((failures + 1))
  elif [[ "$out" != *"$expected"* ]]; then
    echo "FAIL $name: exit status $status, but the message lacks \"$expected\": $out"
    failures=$((failures + 1))
  elif [[ "$out" == *"/executor"* ]]; then
    echo "FAIL $name: refused, but nodes were listed: $out"
    failures=$((failures + 1))
  else
    echo "ok   $name: exit status $status: $(grep -m1 'requires the' <<<"$out")"
  fi
}

# expect_accepted NAME ARGS...: roslaunch must exit 0 and list the executor and the hardware.
expect_accepted() {
  local name=$1
  shift
  local out status
  out=$(roslaunch --nodes "$launch" tree:="$tree" "$@" 2>&1)
  status=$?
  if [ $status -ne 0 ] || [[ "$out" != *"/executor"* ]] || [[ "$out" != *"/hardware"* ]]; then
    echo "FAIL $name: exit status $status for $*: $out"
    failures=$((failures + 1))
  else
    echo "ok   $name: accepted"
  fi
}

expect_refused sim_false_without_hardware \
  "requires the 'hardware:=PKG/CLASS (sim:=false starts no simulator: pass the lookup name of your Hardware plugin" \
  sim:=false
expect_refused sim_false_with_empty_hardware "requires the 'hardware:=PKG/CLASS" sim:=false hardware:=
expect_refused driver_with_sim \
  "requires the 'sim:=false (hardware:=my_pkg/MyDriver names a driver, and sim:=true runs the simulator" \
  hardware:=my_pkg/MyDriver
expect_refused driver_with_explicit_sim_true "hardware:=my_pkg/MyDriver names a driver" \
  sim:=true hardware:=my_pkg/MyDriver
expect_accepted simulated
expect_accepted simulated_naming_the_simulator hardware:=adaptive_bt/SimHardware
expect_accepted own_driver sim:=false hardware:=my_pkg/MyDriver

# expect_params NAME LAUNCH PRESENT_REGEX ABSENT_REGEX ARGS...: `roslaunch --dump-params` lists a
# parameter matching PRESENT_REGEX and none matching ABSENT_REGEX ("" skips a check).
expect_params() {
  local name=$1 file=$2 present=$3 absent=$4
  shift 4
  local out
  out=$(roslaunch --dump-params "$file" "$@" 2>&1)
  if [ -n "$present" ] && ! grep -qE "$present" <<<"$out"; then
    echo "FAIL $name: no parameter matching '$present' for $*: $out"
    failures=$((failures + 1))
  elif [ -n "$absent" ] && grep -qE "$absent" <<<"$out"; then
    echo "FAIL $name: a parameter matching '$absent' for $*: $(grep -E "$absent" <<<"$out")"
    failures=$((failures + 1))
  else
    echo "ok   $name"
  fi
}
# The scene is the simulator's: a driver of one's own gets none (a plugin refuses parameters it
# does not read, so it would not start).
expect_params scene_for_the_simulator "$launch" '^/hardware/scene: ' '' tree:="$tree"
expect_params no_scene_for_a_driver "$launch" '^/hardware/hardware: my_pkg/MyDriver' '^/hardware/scene:' \
  tree:="$tree" sim:=false hardware:=my_pkg/MyDriver
# The task file passes bringup's arguments through: a driver, and the stop path's priority.
task="$src/launch/needle_valve_tighten.launch"
expect_params task_file_takes_a_driver "$task" '^/hardware/hardware: my_pkg/MyDriver' '^/hardware/scene:' \
  sim:=false hardware:=my_pkg/MyDriver
expect_params task_file_rt_priority_executor "$task" '^/executor/tick_thread_priority: 10$' '' rt_priority:=10
expect_params task_file_rt_priority_hardware "$task" '^/hardware/arm_thread_priority: 10$' '' rt_priority:=10

if [ $failures -ne 0 ]; then
  echo "$failures case(s) failed"
  exit 1
fi
echo "bringup.launch: all refusals and acceptances as expected"
