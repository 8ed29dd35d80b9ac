#!/usr/bin/env bash
# bt_run --plugins: a node library from a separately built package, loaded by lookup name.
# usage: bt_run_plugins_test.sh BT_RUN DATA_DIR   (ROS_PACKAGE_PATH/CMAKE_PREFIX_PATH set by ctest)
set -u
BT_RUN=$1
DATA=$2
failures=0
out=$("$BT_RUN" --plugins adaptive_bt_test_plugins/CounterNodes --trace "$DATA/plugin_tree.xml" 2>&1)
rc=$?
expected="tick 1 -> SUCCESS | Done:S"
if [ $rc -ne 0 ] || [ "$out" != "$expected" ]; then
  echo "FAIL plugin tree: exit $rc"; echo "$out"; failures=$((failures+1))
fi
out=$("$BT_RUN" --plugins adaptive_bt_test_plugins/NoSuchLibrary --models 2>&1)
rc=$?
if [ $rc -ne 2 ] || ! grep -q "declared node libraries: .*adaptive_bt_test_plugins/CounterNodes" <<<"$out"; then
  echo "FAIL unknown library: exit $rc"; echo "$out"; failures=$((failures+1))
fi
out=$("$BT_RUN" --trace "$DATA/plugin_tree.xml" 2>&1)
rc=$?
if [ $rc -ne 2 ] || ! grep -q "unknown node ID 'adaptive_bt_test_plugins.Increment'" <<<"$out"; then
  echo "FAIL tree without plugin: exit $rc"; echo "$out"; failures=$((failures+1))
fi
out=$("$BT_RUN" --plugins adaptive_bt_test_plugins/CounterNodes --models 2>&1)
if ! grep -q '<Action ID="adaptive_bt_test_plugins.Increment">' <<<"$out"; then
  echo "FAIL models with plugin"; failures=$((failures+1))
fi
echo "$((4-failures)) passed, $failures failed"
[ $failures -eq 0 ]
