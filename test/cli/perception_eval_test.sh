#!/usr/bin/env bash
# perception_eval on a shortened run (40 views) against the accuracy targets of issue 8, at both
# distances: tag position error p95 < 5 mm near and < 10 mm far, handle angle error p95 < 3° and
# at least 98 % of the tags in view detected near and far, no detection of an id the device does
# not have, the device axis (the approach) within 10° (the issue sets no target: 200 views give
# 0.99° near, 1.66° far at the 95th percentile); and without --by-distance its output is exactly
# the four figures.
# usage: perception_eval_test.sh PERCEPTION_EVAL
set -u
EVAL=$1
out=$("$EVAL" --n 40 --seed 1 --by-distance) || { echo "FAIL: perception_eval exited with $?"; exit 1; }
echo "$out"
echo "$out" | awk '
  $1 == "tag_pos_err_mm_p95_near"       { seen++; if (!($2 < 5))     { print "FAIL: " $0 " (target < 5)"; bad++ } }
  $1 == "tag_pos_err_mm_p95_far"        { seen++; if (!($2 < 10))    { print "FAIL: " $0 " (target < 10)"; bad++ } }
  $1 ~ /^handle_angle_err_deg_p95/      { seen++; if (!($2 < 3))     { print "FAIL: " $0 " (target < 3)"; bad++ } }
  $1 ~ /^detection_rate/                { seen++; if (!($2 >= 0.98)) { print "FAIL: " $0 " (target >= 0.98)"; bad++ } }
  $1 ~ /^device_axis_err_deg_p95/       { seen++; if (!($2 < 10))    { print "FAIL: " $0 " (the approach axis; bound < 10)"; bad++ } }
  $1 == "false_id_detections"           { seen++; if ($2 != 0)       { print "FAIL: " $0 " (target 0)"; bad++ } }
  END { if (seen != 11) { print "FAIL: expected the eleven figures, found " seen + 0; bad++ } exit bad > 0 }' || exit 1
short=$("$EVAL" --n 4 --seed 1) || { echo "FAIL: perception_eval exited with $?"; exit 1; }
lines=$(echo "$short" | wc -l)
[ "$lines" = 4 ] || { echo "FAIL: without --by-distance expected 4 lines, got $lines"; exit 1; }
# Bad arguments are refused with the usage.
if "$EVAL" --n 2>/dev/null; then echo "FAIL: --n without a value was accepted"; exit 1; fi
if "$EVAL" --views 3 2>/dev/null; then echo "FAIL: an unknown argument was accepted"; exit 1; fi
echo "perception_eval_test: ok"
