#!/bin/bash
# The demo through roslaunch (`make run`): the needle valve tightened on the simulated robot in
# one nodelet manager (launch/needle_valve_tighten.launch), the goal sent with run_task, which
# prints the progress. Ends with one summary line, "run_demo: SUCCESS ..." or
# "run_demo: FAILURE ...", carrying run_task's final line (with the run's report path once
# run_task prints it), and exits 0 only on SUCCESS.
#
#   tools/run_demo.sh [--build DIR] [--port N] [--rtf X] [--tree FILE] [--experience FILE]
#                     [--fresh-experience] [--launch-timeout S] [--task-timeout S]
#                     [-- ROSLAUNCH_ARG:=VALUE ...]
#
# The experience store (build/ros_home/run_demo_experience.db by default) is kept across runs,
# so later runs select from what earlier ones recorded; --fresh-experience starts it empty.
#
# It runs its own master on port N (11411 by default, or the next free one above it), so a
# running roscore on 11311 is not disturbed, and prints the ROS_MASTER_URI to export for
# bt_monitor or rostopic in another terminal. Ctrl-C (or SIGTERM) cancels the goal (the
# executor runs the recovery; a second one leaves without waiting), then stops the launch.
# Every process it started is gone when it exits: the launch is stopped with SIGINT (roslaunch
# stops its nodes), then whatever still runs with this run's ROS_MASTER_URI is terminated, and
# that is reported as a failure (exit status 3).
#
# Exit status: 0 SUCCESS; 1 FAILURE of the task; 2 bad arguments or the launch did not come up;
# 3 processes were left behind (terminated by the script); 130 interrupted.
set -u

source_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# shellcheck source=master_processes.sh
source "$source_dir/tools/master_processes.sh"
build_dir="$source_dir/build"
port=11411
rtf=2.0
tree=""
experience=""
fresh_experience=0
launch_timeout_s=90
task_timeout_s=600
extra_args=()

usage() { sed -n '2,25p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; }
while [ $# -gt 0 ]; do
  case "$1" in
    --build) build_dir="$2"; shift 2 ;;
    --port) port="$2"; shift 2 ;;
    --rtf) rtf="$2"; shift 2 ;;
    --tree) tree="$2"; shift 2 ;;
    --experience) experience="$2"; shift 2 ;;
    --fresh-experience) fresh_experience=1; shift ;;
    --launch-timeout) launch_timeout_s="$2"; shift 2 ;;
    --task-timeout) task_timeout_s="$2"; shift 2 ;;
    --) shift; extra_args=("$@"); break ;;
    -h|--help) usage; exit 0 ;;
    *) echo "run_demo: unknown argument '$1'" >&2; usage >&2; exit 2 ;;
  esac
done
build_dir="$(cd "$build_dir" 2>/dev/null && pwd)" || { echo "run_demo: no build directory; run make build first" >&2; exit 2; }
for f in "$build_dir/devel/setup.bash" "$build_dir/bin/run_task"; do
  [ -e "$f" ] || { echo "run_demo: $f is missing; run make build first" >&2; exit 2; }
done

# Debian's python3 first (a pyenv python3 breaks the ROS tools); this build's devel space and
# this source tree as the package, as the tool wrappers in build/bin do.
export PATH="/usr/bin:/bin:$PATH"
# The setup file reads variables that may be unset.
set +u
# shellcheck disable=SC1091
source "$build_dir/devel/setup.bash"
set -u
export ROS_PACKAGE_PATH="$source_dir${ROS_PACKAGE_PATH:+:$ROS_PACKAGE_PATH}"
export ROS_HOME="${ROS_HOME:-$build_dir/ros_home}"
mkdir -p "$ROS_HOME"
[ -n "$experience" ] || experience="$ROS_HOME/run_demo_experience.db"
[ $fresh_experience -eq 1 ] && rm -f "$experience" "$experience-wal" "$experience-shm"

port_in_use() { (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null; }
first_port=$port
while port_in_use "$port"; do
  port=$((port + 1))
  if [ $port -gt $((first_port + 50)) ]; then
    echo "run_demo: FAILURE: no free port in $first_port..$((first_port + 50)) for the master" >&2
    exit 2
  fi
done
export ROS_MASTER_URI="http://localhost:$port"
export ROS_IP=127.0.0.1

start_s=$SECONDS
echo "run_demo: master on port $port; to watch from another terminal:"
echo "  export ROS_MASTER_URI=$ROS_MASTER_URI"
echo "  build/bin/bt_monitor   # or: rostopic echo /executor/status"

# Job control: each background job gets a process group of its own and keeps SIGINT (a plain
# script's background jobs ignore it, and then roslaunch cannot be stopped with it), and a
# Ctrl-C in the terminal reaches only this script, which passes it on in order.
set -m
launch_args=(real_time_factor:="$rtf" experience:="$experience")
[ -n "$tree" ] && launch_args+=(tree:="$tree")
launch_log="$ROS_HOME/run_demo_launch.log"
if [ -n "$tree" ]; then
  launch_file=bringup.launch
  launch_args+=(device:=needle_valve run:=run_demo)
else
  launch_file=needle_valve_tighten.launch
fi
roslaunch -p "$port" adaptive_bt "$launch_file" "${launch_args[@]}" "${extra_args[@]}" >"$launch_log" 2>&1 &
launch_pid=$!
echo "run_demo: roslaunch adaptive_bt $launch_file ${launch_args[*]}${extra_args[*]:+ ${extra_args[*]}} (log: $launch_log)"

task_pid=""
interrupts=0
timed_out=0
on_interrupt() {
  interrupts=$((interrupts + 1))
  if [ -n "$task_pid" ] && kill -0 "$task_pid" 2>/dev/null; then
    kill -INT "$task_pid" 2>/dev/null
  fi
}
trap on_interrupt INT TERM

stop_launch() {
  if kill -0 "$launch_pid" 2>/dev/null; then
    kill -INT "$launch_pid" 2>/dev/null
    # roslaunch stops its nodes with SIGINT, escalating to SIGTERM after 15 s.
    for _ in $(seq 1 250); do
      kill -0 "$launch_pid" 2>/dev/null || break
      sleep 0.1
    done
  fi
  wait "$launch_pid" 2>/dev/null
  local left
  left="$(processes_of_master "$ROS_MASTER_URI")"
  if [ -n "$left" ]; then
    echo "run_demo: left behind after the launch stopped, terminating:" >&2
    # shellcheck disable=SC2086
    ps -o pid=,args= -p $(echo $left | tr ' ' ',') >&2
    # shellcheck disable=SC2086
    kill -TERM $left 2>/dev/null
    sleep 2
    left="$(processes_of_master "$ROS_MASTER_URI")"
    # shellcheck disable=SC2086
    [ -n "$left" ] && kill -KILL $left 2>/dev/null
    return 1
  fi
  return 0
}

# run_task waits for the executor's RunTask server (the executor takes goals once the hardware,
# perception and planning are up); the master must answer first.
for _ in $(seq 1 $((launch_timeout_s * 10))); do
  port_in_use "$port" && break
  kill -0 "$launch_pid" 2>/dev/null || break
  sleep 0.1
done
summary=""
status=2
if ! kill -0 "$launch_pid" 2>/dev/null; then
  summary="FAILURE: roslaunch exited before the master came up; see $launch_log"
  tail -n 20 "$launch_log" >&2
elif [ $interrupts -gt 0 ]; then
  summary="FAILURE: interrupted before the goal was sent"
  status=130
else
  task_log="$ROS_HOME/run_demo_task.log"
  : >"$task_log"
  "$build_dir/bin/run_task" main --server-timeout "$launch_timeout_s" >"$task_log" 2>&1 &
  task_pid=$!
  # The progress as it comes, from a job of its own (a Ctrl-C must not end the printing while
  # run_task still cancels the goal).
  tail -n +1 -f --pid="$task_pid" "$task_log" &
  tail_pid=$!
  watchdog_at=$((SECONDS + task_timeout_s))
  while kill -0 "$task_pid" 2>/dev/null; do
    if [ $SECONDS -ge $watchdog_at ]; then
      echo "run_demo: no result within $task_timeout_s s; cancelling the goal" >&2
      timed_out=1
      kill -INT "$task_pid" 2>/dev/null  # the first cancels, a later one leaves at once
      watchdog_at=$((SECONDS + 60))
    fi
    sleep 0.2
  done
  wait "$task_pid" 2>/dev/null
  task_status=$?
  wait "$tail_pid" 2>/dev/null
  last_line="$(grep -v '^\s*$' "$task_log" | tail -n 1)"
  if [ "$task_status" -eq 0 ] && [[ "$last_line" == SUCCESS* ]]; then
    summary="$last_line"
    status=0
  elif [ $interrupts -gt 0 ]; then
    summary="FAILURE: interrupted; run_task: ${last_line:-no output}"
    status=130
  elif [ $timed_out -gt 0 ]; then
    summary="FAILURE: no result within $task_timeout_s s; run_task: ${last_line:-no output}"
    status=1
  else
    [[ "$last_line" == FAILURE* ]] && summary="$last_line" ||
      summary="FAILURE: run_task exited with status $task_status: ${last_line:-no output}"
    [ "$task_status" -eq 2 ] && tail -n 20 "$launch_log" >&2
    status=1
  fi
fi

# The executor writes the report after the result, on a thread of its own, into DIR.writing,
# renamed to DIR when done (the plot takes a few seconds). Stopping the launch before that
# would interrupt the plot (roslaunch signals the manager's whole process group).
report_dir="$(sed -n 's/.*(report: \([^)]*\)).*/\1/p' <<<"${last_line:-}" | tail -n 1)"
if [ -n "$report_dir" ] && [ $interrupts -eq 0 ]; then
  report_wait_until=$((SECONDS + 60))
  while [ ! -d "$report_dir" ] && [ ! -d "$report_dir.incomplete" ] && [ $SECONDS -lt $report_wait_until ] &&
    [ $interrupts -eq 0 ]; do
    sleep 0.2
  done
  if [ -d "$report_dir.incomplete" ]; then
    echo "run_demo: the report is incomplete: $report_dir.incomplete (see its plot.log)" >&2
  elif [ ! -d "$report_dir" ]; then
    echo "run_demo: the report $report_dir was not complete within 60 s" >&2
  elif [ ! -s "$report_dir/timeline.png" ]; then
    echo "run_demo: the report $report_dir has no timeline.png (see $report_dir/plot.log)" >&2
  fi
fi

trap '' INT  # the launch is being stopped: a second Ctrl-C must not leave it half-way
if ! stop_launch; then
  [ $status -eq 0 ] && summary="FAILURE: processes were left behind (see above); the task: $summary"
  [ $status -eq 0 ] && status=3
fi
echo "run_demo: $summary ($((SECONDS - start_s)) s, real-time factor $rtf, master $ROS_MASTER_URI)"
exit $status
