#!/usr/bin/env bash
# bt_run with an adaptive task, the experience tool and the report tool, from the command line.
# usage: adaptive_cli_test.sh BIN_DIR SOURCE_DIR
set -u
BIN=$1
SRC=$2
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
failures=0
passes=0

expect() {  # expect NAME WANT_RC REGEX -- CMD...
  local name=$1 want_rc=$2 regex=$3
  shift 4
  local out rc
  out=$("$@" 2>&1)
  rc=$?
  if [ "$rc" != "$want_rc" ] || ! grep -Eq -- "$regex" <<<"$out"; then
    echo "FAIL $name: exit $rc (expected $want_rc), output does not match /$regex/:"; echo "$out" | head -20
    failures=$((failures+1)); return
  fi
  passes=$((passes+1))
}

EXAMPLE=$SRC/trees/examples/adaptive_task.xml
expect run 0 '^SUCCESS after 5 ticks' -- "$BIN/bt_run" "$EXAMPLE"
expect events 0 '"event":"attempt_ended".*"outcome":"strategy_failed".*"counted":true' -- "$BIN/bt_run" "$EXAMPLE"
expect expand 0 '<AttemptLoop task="demo" max_attempts="3" name="demo">' -- "$BIN/bt_run" --expand "$EXAMPLE"
expect expand_monitor 0 '<SubTree ID="FastStrategy" _successIf="demo_strategy != .fast."' -- "$BIN/bt_run" --expand "$EXAMPLE"
expect models 0 'ID="SelectStrategy"' -- "$BIN/bt_run" --models

# A load error inside an adaptive task names the file and line.
sed 's/type="adaptive_bt\/CostMinimizingSelector"/type="adaptive_bt\/NoSuchSelector"/' "$EXAMPLE" > "$TMP/bad.xml"
expect bad_selector 2 "bad.xml:13: no adaptive_bt::StrategySelector plugin named 'adaptive_bt/NoSuchSelector'.*known: .*adaptive_bt/CostMinimizingSelector" -- "$BIN/bt_run" "$TMP/bad.xml"

# Recording, then the experience tool.
expect record 0 '^SUCCESS after 5 ticks' -- "$BIN/bt_run" --experience "$TMP/x.db" "$EXAMPLE"
expect record_again 0 '^SUCCESS' -- "$BIN/bt_run" --experience "$TMP/x.db" "$EXAMPLE"
expect check 0 '^attempts 4 samples [1-9][0-9]*$' -- "$BIN/experience" check "$TMP/x.db"
expect stats 0 'demo / fast: 4 attempts \(4 counted\)' -- "$BIN/experience" stats "$TMP/x.db"
expect stats_trials 0 'demo: 2 trials, 2 succeeded' -- "$BIN/experience" stats "$TMP/x.db"
expect export 0 'wrote trials.csv, attempts.csv and 1 samples file' -- "$BIN/experience" export "$TMP/x.db" --csv "$TMP/csv"
if [ "$(wc -l < "$TMP/csv/attempts.csv")" != 5 ] || ! head -1 "$TMP/csv/samples_demo.csv" | grep -q '^attempt_id,seq,t_s,state_raw,state$'; then
  echo "FAIL export_content"; head -3 "$TMP/csv/attempts.csv" "$TMP/csv/samples_demo.csv"; failures=$((failures+1))
else
  passes=$((passes+1))
fi

# A version-1 store (test/data/experience_store_v1.sql): read-only commands refuse it and say how
# to migrate; migrate does it once; its attempt with an infinite state becomes unknown, which
# stats and export show as such (empty fields, never a number); check compares each attempt
# with the sample rows stored for it.
/usr/bin/python3 -c 'import sqlite3, sys; sqlite3.connect(sys.argv[1]).executescript(open(sys.argv[2]).read())' \
  "$TMP/v1.db" "$SRC/test/data/experience_store_v1.sql"
expect v1_check 2 "schema version 1 .*experience migrate $TMP/v1.db" -- "$BIN/experience" check "$TMP/v1.db"
expect v1_migrate 0 'migrated from schema version 1 to 2' -- "$BIN/experience" migrate "$TMP/v1.db"
expect v1_migrate_again 0 'already schema version 2, nothing to do' -- "$BIN/experience" migrate "$TMP/v1.db"
expect v1_check_migrated 0 '^attempts 3 samples 7$' -- "$BIN/experience" check "$TMP/v1.db"
expect v1_stats 0 'tighten / low_torque: 2 attempts \(0 counted, 1 of unknown state\), 5 samples' -- \
  "$BIN/experience" stats "$TMP/v1.db"
expect v1_export 0 'wrote trials.csv' -- "$BIN/experience" export "$TMP/v1.db" --csv "$TMP/v1csv"
expect v1_export_known 0 '^10,3,0,tighten,low_torque,1,speed=1,12.5,10.5,1,strategy_finished,' -- cat "$TMP/v1csv/attempts.csv"
expect v1_export_unknown 0 '^20,8,0,tighten,low_torque,1,speed=1,,,0,condition_fired,' -- cat "$TMP/v1csv/attempts.csv"
expect v1_export_unknown_sample 0 '^20,1,2,,,30,1$' -- cat "$TMP/v1csv/samples_tighten.csv"
expect v1_export_known_sample 0 '^11,1,7.5,8.5,0,19,2.5$' -- cat "$TMP/v1csv/samples_tighten.csv"
/usr/bin/python3 -c 'import sqlite3, sys; db = sqlite3.connect(sys.argv[1]); db.execute("DELETE FROM samples WHERE attempt_id = 10 AND seq = 1"); db.commit()' "$TMP/v1.db"
expect v1_check_lost_sample 1 'attempt 10 recorded 3 samples, but 2 are stored' -- "$BIN/experience" check "$TMP/v1.db"
/usr/bin/python3 -c 'import sqlite3, sys; db = sqlite3.connect(sys.argv[1]); db.execute("INSERT INTO samples VALUES(10, 1, 2.5, 11.5, 1, x\x27\x27)"); db.execute("INSERT INTO samples VALUES(20, 5, 9.0, 1.0, 1, x\x27\x27)"); db.commit()' "$TMP/v1.db"
expect v1_check_flag_mismatch 1 'sample 5 of attempt 20 has state_known 1, its attempt has 0' -- "$BIN/experience" check "$TMP/v1.db"
expect migrate_usage 2 'wrong arguments' -- "$BIN/experience" migrate "$TMP/v1.db" extra

# Bad input gives a clear error, never a crash.
expect missing 2 'does not exist' -- "$BIN/experience" check "$TMP/nothing.db"
head -c 10000 /dev/urandom > "$TMP/garbage.db"
expect garbage 2 'garbage.db cannot be read: file is not a database' -- "$BIN/experience" check "$TMP/garbage.db"
expect usage 2 'unknown command' -- "$BIN/experience" frobnicate "$TMP/x.db"
expect usage_export 2 'wrong arguments' -- "$BIN/experience" export "$TMP/x.db"
expect bad_store 2 'bt_run: .*cannot' -- "$BIN/bt_run" --experience "$TMP/garbage.db" "$EXAMPLE"
expect report_garbage 2 'report: .*garbage.db cannot be read: file is not a database' -- \
  "$BIN/report" "$TMP/garbage.db" --trial 1 --out "$TMP/r"

# The lockstep demo on the simulator (make run).
expect sim_demo 0 '^-- SUCCESS in .*attempts: fast, .*strong; counted 1; .*damage events 0; .*\(tight\)' -- "$BIN/sim_demo" --quiet
expect sim_demo_events 0 'condition_fired by effort_limit \(joint6 effort' -- "$BIN/sim_demo"
expect sim_demo_record 0 '^-- SUCCESS' -- "$BIN/sim_demo" --quiet --trials 2 --experience "$TMP/sim.db"
expect sim_demo_check 0 '^attempts [1-9][0-9]* samples [1-9][0-9]*$' -- "$BIN/experience" check "$TMP/sim.db"
expect sim_demo_report_command 0 "^   report: build/bin/report $TMP/sim_once.db --trial 2 --out report_tighten_trial2$" -- \
  "$BIN/sim_demo" --quiet --experience "$TMP/sim_once.db" --trials 2

# The report of a recorded lockstep trial, and what bad input says (build/bin/report).
expect report 0 "^report: $TMP/report2$" -- "$BIN/report" "$TMP/sim.db" --trial 2 --out "$TMP/report2"
expect report_table_head 0 '^\| attempt \| strategy \| outcome \| ended by \| duration \(s\) \| peak effort vs limit \| counted \| reason \|$' -- \
  cat "$TMP/report2/attempts.md"
expect report_table_done 0 '^\| [0-9]+ \| strong \| task_complete \| [^|]+ \| [0-9.]+ \| joint6 [0-9.]+ / [0-9.]+ N·m \([0-9]+ %\) \| yes \|' -- \
  cat "$TMP/report2/attempts.md"
expect report_table_limit 0 '^\| [0-9]+ \| fast \| condition_fired \| effort_limit \| [0-9.]+ \| joint6 [0-9.]+ / [0-9.]+ N·m \(1[0-9][0-9] %\) \|' -- \
  cat "$TMP/report2/attempts.md"
png_size=$(stat -c %s "$TMP/report2/timeline.png" 2>/dev/null || echo 0)
if [ "$(head -c 8 "$TMP/report2/timeline.png" 2>/dev/null | od -An -tx1 | tr -d ' \n')" != 89504e470d0a1a0a ] || [ "$png_size" -lt 10000 ]; then
  echo "FAIL report_png: $TMP/report2/timeline.png is not a PNG of at least 10000 bytes ($png_size)"
  cat "$TMP/report2/plot.log" 2>/dev/null; failures=$((failures+1))
else
  passes=$((passes+1))
fi
expect report_unknown_trial 2 "no trial 9; it holds 2 trial\(s\): 1 \(tighten, run 'sim_demo' #0\), 2 \(tighten, run 'sim_demo' #1\)" -- \
  "$BIN/report" "$TMP/sim.db" --trial 9 --out "$TMP/report9"
expect report_missing_db 2 'nothing.db does not exist' -- "$BIN/report" "$TMP/nothing.db" --trial 1 --out "$TMP/r"
expect report_missing_trial 2 'report: --trial N is missing' -- "$BIN/report" "$TMP/sim.db" --out "$TMP/r"
expect report_bad_trial 2 "report: --trial 'two': expected a trial id" -- "$BIN/report" "$TMP/sim.db" --trial two --out "$TMP/r"
expect report_extra 2 "report: unexpected argument 'extra'" -- "$BIN/report" "$TMP/sim.db" extra --trial 1 --out "$TMP/r"
expect sim_demo_bad_arg 2 "unknown argument '--frobnicate'" -- "$BIN/sim_demo" --frobnicate
expect sim_demo_no_device 2 'has no valve, e-stop or item to manipulate' -- "$BIN/sim_demo" --scene "$SRC/test/cli/nothing_to_manipulate.yaml"
expect sim_demo_unknown_task 2 "unknown task 'tighten'; expected one of: needle_valve_tighten needle_valve_loosen walk_and_manipulate" -- "$BIN/sim_demo" --task tighten
expect sim_demo_baseline_alone 2 '--baseline needs --task' -- "$BIN/sim_demo" --baseline
expect sim_demo_task_and_tree 2 '--task and --tree exclude each other' -- "$BIN/sim_demo" --task estop_press --tree "$SRC/trees/examples/adaptive_task.xml"
expect sim_demo_task_not_here 2 'task walk_and_manipulate cannot run in this build' -- "$BIN/sim_demo" --task walk_and_manipulate
expect sim_demo_task 0 '^-- SUCCESS .*estop latched$' -- "$BIN/sim_demo" --task estop_press --quiet

echo "adaptive_cli_test: $passes passed, $failures failed"
[ "$failures" = 0 ]
