#!/bin/bash
# `make run` in CI, shortened: tools/run_demo.sh with the given arguments (a higher real-time
# factor). Fails when the demo fails, when its summary line is missing or names no complete
# report (attempts.md and a PNG timeline.png), or when a process of its master is still running
# afterwards (checked here too, not only by the script).
#   run_demo_ci_test.sh SOURCE_DIR BUILD_DIR [run_demo.sh arguments...]
set -u
source_dir="$1"
build_dir="$2"
shift 2
# shellcheck source=../../tools/master_processes.sh
source "$source_dir/tools/master_processes.sh"
out="$(mktemp)"
trap 'rm -f "$out"' EXIT
"$source_dir/tools/run_demo.sh" --build "$build_dir" "$@" 2>&1 | tee "$out"
status=${PIPESTATUS[0]}
failed=0
summary="$(grep '^run_demo: \(SUCCESS\|FAILURE\)' "$out" | tail -n 1)"
if [ -z "$summary" ]; then
  echo "run_demo_ci_test: FAIL: no summary line 'run_demo: SUCCESS|FAILURE ...' in the output"
  failed=1
elif [[ "$summary" != "run_demo: SUCCESS"* ]]; then
  echo "run_demo_ci_test: FAIL: the demo did not succeed: $summary"
  failed=1
fi
# The summary names the run's report: the attempt table and the timeline plot, complete.
report_dir="$(sed -n 's/.*(report: \([^)]*\)).*/\1/p' <<<"$summary" | tail -n 1)"
if [ -z "$report_dir" ]; then
  echo "run_demo_ci_test: FAIL: the summary names no report: $summary"
  failed=1
else
  for f in attempts.md timeline.png; do
    [ -s "$report_dir/$f" ] || { echo "run_demo_ci_test: FAIL: the report $report_dir has no $f"; failed=1; }
  done
  if [ -s "$report_dir/timeline.png" ] && [ "$(head -c 8 "$report_dir/timeline.png" | od -An -tx1 | tr -d ' \n')" != 89504e470d0a1a0a ]; then
    echo "run_demo_ci_test: FAIL: $report_dir/timeline.png is not a PNG"
    failed=1
  fi
fi
if [ "$status" -ne 0 ]; then
  echo "run_demo_ci_test: FAIL: run_demo.sh exited with status $status"
  failed=1
fi
uri="$(sed -n 's/^  export ROS_MASTER_URI=//p' "$out" | head -n 1)"
if [ -z "$uri" ]; then
  echo "run_demo_ci_test: FAIL: run_demo.sh printed no ROS_MASTER_URI to export"
  failed=1
else
  left="$(processes_of_master "$uri")"
  if [ -n "$left" ]; then
    echo "run_demo_ci_test: FAIL: processes of $uri still run:"
    # shellcheck disable=SC2086
    ps -o pid=,args= -p "$(echo $left | tr ' ' ',')"
    failed=1
  fi
fi
[ $failed -eq 0 ] && echo "run_demo_ci_test: PASS: $summary"
exit $failed
