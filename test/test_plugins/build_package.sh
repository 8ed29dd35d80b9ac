#!/usr/bin/env bash
# Builds this package on its own against adaptive_bt's devel space (adaptive_bt is not rebuilt).
# usage: build_package.sh SOURCE_DIR BUILD_DIR ADAPTIVE_BT_DEVEL_SPACE
set -euo pipefail
src=$1 build=$2 devel=$3
export PATH=/usr/bin:/bin:$PATH
cmake -S "$src" -B "$build" -DCMAKE_PREFIX_PATH="$devel" -DCATKIN_DEVEL_PREFIX="$build/devel" \
  -DCATKIN_ENABLE_TESTING=OFF -DPYTHON_EXECUTABLE=/usr/bin/python3 > "$build.configure.log" 2>&1 \
  || { cat "$build.configure.log"; exit 1; }
cmake --build "$build" -j2
test -f "$build/devel/lib/libadaptive_bt_test_plugins.so"
echo "built $build/devel/lib/libadaptive_bt_test_plugins.so against $devel"
