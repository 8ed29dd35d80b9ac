#!/usr/bin/env bash
# bt_run against its command-line contract (ARCHITECTURE.md §7): traces, output forms, exit codes.
# usage: bt_run_cli_test.sh BT_RUN DATA_DIR
set -u
BT_RUN=$1
DATA=$2
failures=0
passes=0

check() {  # check NAME EXPECTED_RC EXPECTED_STDOUT_FILE_OR_TEXT -- ARGS...
  local name=$1 want_rc=$2 want=$3
  shift 4
  local out rc
  out=$("$BT_RUN" "$@" 2>/tmp/bt_run_cli_stderr.$$)
  rc=$?
  local expected
  if [ -f "$want" ]; then expected=$(cat "$want"); else expected=$want; fi
  if [ "$rc" != "$want_rc" ]; then
    echo "FAIL $name: exit $rc, expected $want_rc"; cat /tmp/bt_run_cli_stderr.$$; failures=$((failures+1)); return
  fi
  if [ "$expected" != "*" ] && [ "$out" != "$expected" ]; then
    echo "FAIL $name: stdout differs"; diff <(echo "$expected") <(echo "$out"); failures=$((failures+1)); return
  fi
  passes=$((passes+1))
}

check_match() {  # check_match NAME EXPECTED_RC REGEX -- ARGS...
  local name=$1 want_rc=$2 regex=$3
  shift 4
  local out rc
  out=$("$BT_RUN" "$@" 2>&1)
  rc=$?
  if [ "$rc" != "$want_rc" ] || ! grep -Eq -- "$regex" <<<"$out"; then
    echo "FAIL $name: exit $rc (expected $want_rc), output does not match /$regex/:"; echo "$out" | head -20
    failures=$((failures+1)); return
  fi
  passes=$((passes+1))
}

# The BehaviorTree.CPP 4.10 traces, byte for byte.
for f in "$DATA"/semantics_*.xml; do
  n=$(basename "$f" .xml)
  # shellcheck disable=SC2046
  check "$n" 0 "$DATA/$n.expected" -- $(cat "$DATA/$n.args") --trace "$f"
done

# Without --trace: one line "STATUS after N ticks".
check no_trace_summary 0 "SUCCESS after 3 ticks" -- --steps t,t,t "$DATA/semantics_E4.xml"
check default_run 0 "FAILURE after 1 ticks" -- "$DATA/semantics_E6.xml"
check_match default_run_trace 0 '^tick 1 -> FAILURE \| -$' -- --trace "$DATA/semantics_E6.xml"

# sleep, set and halt steps.
check timeout_in_sleep 0 "tick 1 -> RUNNING | A:R
sleep 150 ms | events during sleep: halt(A)
tick 2 -> FAILURE | -" -- --steps t,sleep:150,t --trace "$DATA/timeout_sleep.xml"
check set_and_halt 0 "set go := true
tick 1 -> RUNNING | A:R
haltTree() | halt(A)
set go := false
tick 2 -> FAILURE | -" -- --steps set:go=true,t,halt,set:go=false,t --trace "$DATA/set_and_halt.xml"

# Exit codes.
check_match tick_throws 1 '^EXCEPTION: .*undefined_variable.* \| events: A:S$' -- --trace "$DATA/throws.xml"
check tick_throws_quiet 1 "" -- "$DATA/throws.xml"
check tick_cap 3 "RUNNING after 10000 ticks" -- "$DATA/forever.xml"
check_match load_error_trace 2 "^EXCEPTION: .*bad_id.xml:4: unknown node ID 'TestActon'; did you mean: TestAction" -- --trace "$DATA/bad_id.xml"
check_match load_error 2 "bad_id.xml:4: unknown node ID 'TestActon'" -- "$DATA/bad_id.xml"
check_match missing_file 2 "does not exist" -- "$DATA/no_such_file.xml"
check_match bad_step 2 "unknown step 'x'" -- --steps t,x "$DATA/semantics_E1.xml"
check_match bad_set 2 "must be true or false" -- --steps set:k=1 "$DATA/semantics_E1.xml"
check_match no_file 2 "no tree file given" --
check_match unknown_option 2 "unknown option '--frobnicate'" -- --frobnicate "$DATA/semantics_E1.xml"
check_match bad_bench 2 "must be a positive integer" -- --bench-ticks 0 "$DATA/semantics_E1.xml"

# Other modes.
check_match models 0 '<Action ID="TestAction">' -- --models
check_match models_condition 0 '<Condition ID="TestCondition">' -- --models
check_match models_adaptive_task 0 '<Control ID="AdaptiveTask">' -- --models
check_match models_shipped 0 '<Action ID="adaptive_bt.MoveArmToJoints">' -- --plugins shipped --models
check_match write_models_no_file 2 "--write-models needs one or more tree files" -- --write-models
check_match write_models_and_models 2 "exclude each other" -- --models --write-models "$DATA/semantics_E1.xml"
check_match bench_ticks 0 '^ns_per_tick [0-9]+(\.[0-9]+)?$' -- --bench-ticks 1000 "$DATA/semantics_E7.xml"
check_match bench_load 0 '^us_per_load [0-9]+(\.[0-9]+)?$' -- --bench-load 10 "$DATA/semantics_E7.xml"
check_match expand 0 '<ReactiveSequence>' -- --expand "$DATA/semantics_E7.xml"

rm -f /tmp/bt_run_cli_stderr.$$
echo "$passes passed, $failures failed"
[ "$failures" -eq 0 ]
