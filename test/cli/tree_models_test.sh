#!/usr/bin/env bash
# The Groot2 models of the shipped trees (docs/engine.md, "Groot2"): tree_models_test.py passes
# on trees/, fails on copies whose model lacks a node, lacks a port or is stale, and
# bt_run --write-models repairs such a copy back to the shipped file, byte for byte.
# usage: tree_models_test.sh BT_RUN SOURCE_DIR PYTHON3
set -u
BT_RUN=$1
SRC=$2
PYTHON=$3
CHECK="$SRC/test/cli/tree_models_test.py"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
passes=0

fail() { echo "FAIL $1"; failures=$((failures+1)); }

expect() {  # expect NAME RC REGEX DIR: the checker on DIR exits RC with a line matching REGEX
  local name=$1 want_rc=$2 regex=$3 dir=$4 out rc
  out=$("$PYTHON" "$CHECK" "$BT_RUN" "$dir" 2>&1)
  rc=$?
  if [ "$rc" != "$want_rc" ] || ! grep -Eq -- "$regex" <<<"$out"; then
    fail "$name: exit $rc (expected $want_rc), output does not match /$regex/:"; echo "$out" | head -20; return
  fi
  passes=$((passes+1))
}

# damage NAME PYTHON_EXPRESSION: a copy of the shipped needle-valve tree with its model edited;
# `model` is its <TreeNodesModel> (ElementTree), `find(id)` its entry of that ID.
tree=trees/tasks/needle_valve_tighten_wrist.xml
damage() {
  local name=$1 edit=$2
  mkdir -p "$work/$name"
  "$PYTHON" - "$SRC/$tree" "$work/$name/tree.xml" "$edit" <<'PY'
import sys, xml.etree.ElementTree as ET
doc = ET.parse(sys.argv[1]); model = doc.getroot().find("TreeNodesModel")
find = lambda i: next(e for e in model if e.get("ID") == i)
exec(sys.argv[3])
doc.write(sys.argv[2], encoding="unicode")
PY
}

# The shipped trees are right.
expect shipped_trees 0 '^[0-9]+ tree file\(s\), 0 problem\(s\)$' "$SRC/trees"

# A model without a node the tree uses.
damage missing_node 'model.remove(find("Strategy"))'
expect missing_node 1 'tree.xml: <Strategy> is used but the model has no entry with ID="Strategy"' "$work/missing_node"

# A model without a port an element of the tree has (a plugin parameter).
damage missing_port 's = find("Strategy"); s.remove(next(p for p in s if p.get("name") == "twist_rad"))'
expect missing_port 1 "<Strategy twist_rad=...> is used but the model of Strategy has no port 'twist_rad'" "$work/missing_port"

# A model without an attribute of <AdaptiveTask> itself.
damage missing_task_port 't = find("AdaptiveTask"); t.remove(next(p for p in t if p.get("name") == "state_window"))'
expect missing_task_port 1 "<AdaptiveTask state_window=...> is used but the model of AdaptiveTask has no port 'state_window'" \
  "$work/missing_task_port"

# A stale model: a port whose description no longer matches bt_run --models.
damage stale_port 'p = next(p for p in find("Strategy") if p.get("name") == "speed_rad_s"); p.text = "old text"'
expect stale_port 1 'the model of Strategy port\(s\) speed_rad_s differ' "$work/stale_port"

# No model at all.
damage no_model 'doc.getroot().remove(model)'
expect no_model 1 'tree.xml: has no <TreeNodesModel>' "$work/no_model"

# --write-models repairs each damaged copy to what the shipped file's model says. (The copies
# were rewritten by ElementTree, so compare the models, not the files.)
for name in missing_node missing_port missing_task_port stale_port no_model; do
  if ! "$BT_RUN" --plugins shipped --write-models "$work/$name/tree.xml" >/dev/null; then
    fail "write_models_$name: bt_run --write-models failed"; continue
  fi
  expect "repaired_$name" 0 '0 problem\(s\)$' "$work/$name"
done

# On a shipped file it changes nothing (the shipped models are what it writes), comments kept.
cp "$SRC/$tree" "$work/unchanged.xml"
out=$("$BT_RUN" --plugins shipped --write-models "$work/unchanged.xml")
if [ "$out" != "$work/unchanged.xml: model up to date (6 entries)" ] || ! cmp -s "$SRC/$tree" "$work/unchanged.xml"; then
  fail "write_models_idempotent: $out"; diff "$SRC/$tree" "$work/unchanged.xml" | head -20
else
  passes=$((passes+1))
fi

# A tree using a node of a library that was not loaded: named, with the way out.
out=$("$BT_RUN" --write-models "$SRC/trees/tasks/needle_valve_tighten_setup.xml" 2>&1)
rc=$?
if [ "$rc" != 2 ] || ! grep -q 'adaptive_bt.StopArm> is neither a registered node type nor an element model; load the node library' <<<"$out"; then
  fail "write_models_unknown_node: exit $rc: $out"
else
  passes=$((passes+1))
fi

echo "$passes passed, $failures failed"
[ "$failures" = 0 ]
