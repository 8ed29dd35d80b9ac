#!/usr/bin/env bash
# Installs adaptive_bt into a fresh prefix and builds this package against the installed headers
# and libraries (not the source tree), then checks it links only the API's libraries.
# usage: build_against_install.sh SOURCE_DIR ADAPTIVE_BT_BUILD_DIR WORK_DIR
set -euo pipefail
src=$1 abt_build=$2 work=$3
export PATH=/usr/bin:/bin:$PATH
rm -rf "$work"
mkdir -p "$work"
cmake --install "$abt_build" --prefix "$work/install" > "$work/install.log" 2>&1 || { cat "$work/install.log"; exit 1; }
bash "$src/build_package.sh" "$src" "$work/build" "$work/install"
lib="$work/build/devel/lib/libadaptive_bt_test_plugins.so"
needed=$(readelf -d "$lib" | awk '/NEEDED/ {print $5}' | tr -d '[]' | grep '^libadaptive_bt' || true)
echo "links: $needed" | tr '\n' ' '; echo
for n in $needed; do
  case "$n" in
    libadaptive_bt_core.so|libadaptive_bt_experience.so|libadaptive_bt_runtime.so) ;;
    *) echo "FAIL: the integrator's package links $n; only the API and the runtime may be linked"; exit 1 ;;
  esac
done
# The installed tree carries no shipped plugin's header: plugins are reached through pluginlib.
for d in selectors estimators conditions strategies; do
  if [ -e "$work/install/include/adaptive_bt/$d" ]; then
    echo "FAIL: the install has include/adaptive_bt/$d"; exit 1
  fi
done
echo "built against the install in $work/install"
