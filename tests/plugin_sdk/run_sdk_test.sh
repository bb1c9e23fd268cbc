#!/bin/sh
# Plugin SDK round trip; see CMakeLists.txt beside this file.
# usage: run_sdk_test.sh BUILD_DIR WORK_DIR CHECK_SOURCE_DIR CMAKE CXX SOURCE_DIR
set -eu
build=$1
work=$2
check_src=$3
cmake=$4
cxx=$5
source_dir=$6
prefix=$work/prefix
plugin=sdk_probe

step() { printf '\n== %s\n' "$*"; }
fail() { printf 'plugin_sdk: FAILED: %s\n' "$*" >&2; exit 1; }

rm -rf "$work"
mkdir -p "$work"

step "install $build to $prefix"
"$cmake" --install "$build" --prefix "$prefix" > "$work/install.log" 2>&1 ||
  { cat "$work/install.log"; fail "cmake --install (is the whole project built?)"; }
dsconflict=$prefix/bin/dsconflict
[ -x "$dsconflict" ] || fail "no installed $dsconflict"
[ -f "$prefix/lib/cmake/dsconflict/dsconflictConfig.cmake" ] || fail "no installed package config"

step "the installed dsconflict searches only its own tree (issue 14)"
# Run from an unrelated folder: every plugin once, no "shadowed" warning, no
# build-tree folder searched; the installed examples validate.
mkdir -p "$work/elsewhere"
(cd "$work/elsewhere" && env -u DSC_PLUGIN_PATH "$dsconflict" plugins) > "$work/plugins0.txt" 2>&1 ||
  { cat "$work/plugins0.txt"; fail "installed dsconflict plugins"; }
if grep -q "shadowed" "$work/plugins0.txt"; then cat "$work/plugins0.txt"; fail "plugins found twice"; fi
if grep -q "$build/plugins" "$work/plugins0.txt"; then cat "$work/plugins0.txt"; fail "searched the build tree"; fi
grep -q "^13 plugins found in: $prefix/lib/dsconflict/plugins\$" "$work/plugins0.txt" ||
  { cat "$work/plugins0.txt"; fail "expected exactly the 13 installed plugins"; }
share=$prefix/share/dsconflict/configs
[ -f "$share/examples/hallways.yaml" ] || fail "examples not installed to $share"
[ -f "$share/worlds/narrow.yaml" ] || fail "worlds not installed to $share"
[ -f "$share/rigs/sick_lms.yaml" ] || fail "rigs not installed to $share"
(cd "$work/elsewhere" && env -u DSC_PLUGIN_PATH "$dsconflict" validate "$share/examples/hallways.yaml") ||
  fail "installed hallways.yaml does not validate"
cat > "$work/all.yaml" <<EOF2
sensors: [{name: laser, plugin: laser_beam}]
indicators: all
runs: [{world: $share/worlds/narrow.yaml}]
EOF2
(cd "$work/elsewhere" && env -u DSC_PLUGIN_PATH "$dsconflict" validate "$work/all.yaml") > "$work/all.txt" 2>&1 ||
  { cat "$work/all.txt"; fail "validate indicators: all"; }
grep -q ", 11 indicators " "$work/all.txt" || { cat "$work/all.txt"; fail "indicators: all is not the 11 indicators"; }

step "scaffold with the installed dsconflict new-indicator"
"$dsconflict" new-indicator "$plugin" --dir "$work/$plugin"
[ -f "$work/$plugin/$plugin.cpp" ] || fail "new-indicator wrote no $plugin.cpp"
[ -f "$work/$plugin/CMakeLists.txt" ] || fail "new-indicator wrote no CMakeLists.txt"
if "$dsconflict" new-indicator "$plugin" --dir "$work/$plugin" 2> "$work/again.err"; then
  fail "new-indicator overwrote existing files"
fi
grep -q "already exists" "$work/again.err" || fail "no 'already exists' message"

step "build the plugin out of tree against the installed package"
"$cmake" -S "$work/$plugin" -B "$work/$plugin/build" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_PREFIX_PATH="$prefix"
"$cmake" --build "$work/$plugin/build"
so=$work/$plugin/build/dsc_$plugin.so
[ -f "$so" ] || fail "no $so"

step "dsconflict plugins finds it through DSC_PLUGIN_PATH"
DSC_PLUGIN_PATH="$work/$plugin/build" "$dsconflict" plugins > "$work/plugins.txt" 2>&1 ||
  { cat "$work/plugins.txt"; fail "dsconflict plugins"; }
grep -q "^indicator $plugin " "$work/plugins.txt" || { cat "$work/plugins.txt"; fail "not listed"; }
grep -q "file: $so" "$work/plugins.txt" || { cat "$work/plugins.txt"; fail "listed from elsewhere"; }

step "the installed dsconflict check-plugin: the skeleton keeps the indicator contract"
"$dsconflict" check-plugin "$so" > "$work/check_plugin.txt" 2>&1 ||
  { cat "$work/check_plugin.txt"; fail "check-plugin on the skeleton"; }
grep -q "^$plugin: keeps the contract\$" "$work/check_plugin.txt" ||
  { cat "$work/check_plugin.txt"; fail "check-plugin did not say the skeleton keeps the contract"; }

step "run it from a program built against the installed package"
"$cmake" -S "$check_src" -B "$work/check" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_PREFIX_PATH="$prefix"
"$cmake" --build "$work/check"
"$work/check/check_plugin" "$so" "$plugin"

step "the installed examples build against the installed package; monitor_carmen runs"
examples=$prefix/share/dsconflict/examples
[ -f "$prefix/include/dsc/monitor.hpp" ] || fail "dsc/monitor.hpp not installed"
[ -f "$examples/monitor_carmen.cpp" ] || fail "examples not installed to $examples"
"$cmake" -S "$examples" -B "$work/examples" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_PREFIX_PATH="$prefix"
"$cmake" --build "$work/examples"
# A CARMEN log of 4 FLASER scans: 361 beams at 2 m, the robot 0.1 m further
# along x each scan.
awk 'BEGIN { for (i = 0; i < 4; ++i) { line = "FLASER 361"; for (b = 0; b < 361; ++b) line = line " 2.00";
       x = 0.1 * i; print line " " x " 0 0 " x " 0 0 " i " sdk " i } }' > "$work/four.log"
# No DSC_PLUGIN_PATH: a program outside the install tree that links the
# installed library finds the plugins installed beside it.
(cd "$work" && env -u DSC_PLUGIN_PATH "$work/examples/monitor_carmen" "$work/four.log" \
  --grid 20) > "$work/monitor.txt" 2>&1 || { cat "$work/monitor.txt"; fail "monitor_carmen"; }
# A header and one line per scan: scan 3 at 0.30 m of travel, one sensor
# (no attribution), advice "laser".
[ "$(grep -c -v '^#' "$work/monitor.txt")" = 4 ] || { cat "$work/monitor.txt"; fail "not 4 scan lines"; }
tail -n 1 "$work/monitor.txt" | grep -q '^3 3.000 0.30 .* - laser$' ||
  { cat "$work/monitor.txt"; fail "unexpected last line"; }
if DSC_PLUGIN_PATH="$prefix/lib/dsconflict/plugins" "$work/examples/monitor_carmen" "$work/none.log" \
  2> "$work/monitor.err"; then fail "monitor_carmen accepted a missing log"; fi
grep -q "^monitor_carmen: error: " "$work/monitor.err" || { cat "$work/monitor.err"; fail "no error line"; }

step "dsconflict run with the plugin from the config's plugin_paths"
cat > "$work/sdk_run.yaml" <<YAML
version: 1
name: sdk_run
plugin_paths: [$plugin/build]
sensors:
  - name: laser
    plugin: laser_beam
    params: {max_range: 8.0, angular_resolution: 0.5, update_rate: 5.0}
indicators:
  - plugin: $plugin
    params: {threshold: [0.1, 0.5]}
  - plugin: total
    params: {threshold: 0.25}
runs:
  - {name: narrow, world: $source_dir/configs/worlds/narrow.yaml, seeds: [1], max_distance_m: 2.0}
sampling: {first_m: 1.0, every_m: 0.5, count: 3}
output: {dir: results, images: false, maps: false}
YAML
env -u DSC_PLUGIN_PATH "$dsconflict" run "$work/sdk_run.yaml" --out "$work/results" -q -j 1
samples=$work/results/samples.csv
[ -f "$samples" ] || fail "no $samples"
grep -q ",$plugin,threshold=0.1," "$samples" || { cat "$samples"; fail "no samples of $plugin"; }
grep -q ",$plugin,threshold=0.5," "$samples" || { cat "$samples"; fail "no samples of $plugin"; }

step "install it into the prefix: found with no DSC_PLUGIN_PATH"
"$cmake" --install "$work/$plugin/build" --prefix "$prefix"
installed=$prefix/lib/dsconflict/plugins/dsc_$plugin.so
[ -f "$installed" ] || fail "plugin not installed to $installed"
env -u DSC_PLUGIN_PATH "$dsconflict" plugins > "$work/plugins2.txt" 2>&1 ||
  { cat "$work/plugins2.txt"; fail "dsconflict plugins"; }
grep -q "file: $installed" "$work/plugins2.txt" || { cat "$work/plugins2.txt"; fail "not found"; }

printf '\nplugin_sdk: OK\n'
