#!/usr/bin/env bash
# Opens report.html and compare.html of a small run in headless Chromium and
# checks them as a reader would see them:
#   * the browser logs no console error (failed scripts, missing files);
#   * the DOM holds the expected figures: the paper's Figures 2(b), 3(b), 4(b)
#     as inline SVG, the three tables, the estimation detail, the runs' charts
#     and pictures; compare.html its three figures and verdicts;
#   * screenshots of both pages are kept in ARTIFACTS.
# Usage: run_browser_test.sh DSCONFLICT SOURCE_DIR ARTIFACTS
# Exit 77 (ctest: skipped) when Chromium is not installed.
set -euo pipefail
cli="$1"; src="$2"; artifacts="$3"
browser="$(command -v chromium || command -v chromium-browser || true)"
if [ -z "$browser" ]; then
  echo "SKIPPED: Chromium is not installed (tools/bootstrap.sh test installs Debian's chromium)"
  exit 77
fi
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir -p "$artifacts"
fail() { echo "FAILED: $*"; exit 1; }

cat > "$work/small.yaml" <<YAML
name: browser-small
sensors:
  - {name: laser, plugin: laser_beam, params: {max_range: 8.0, max_used_range: 8.0}}
  - {name: sonar, plugin: sonar_cone, params: {max_range: 6.5}}
indicators:
  - {plugin: total}
  - {plugin: gambino}
  - {plugin: area, params: {threshold: [0.25, 0.5, 1.0], size: [50, 100]}}
runs:
  - {name: narrow, world: '$src/configs/worlds/narrow.yaml', seeds: [1, 2], sim: {laser: {max_range_m: 8.0, quantum_m: 0.001}}}
  - {name: window, world: '$src/configs/worlds/window.yaml', seeds: [1], sim: {laser: {max_range_m: 8.0, quantum_m: 0.001}}}
sampling: {first_m: 1.0, every_m: 0.5, count: 4}
evaluation: {score: [mean_suspect, mean_grid]}
output: {dir: '$work/a', maps_at: {gambino: {threshold: 2.0}}}
YAML
sed -e "s|name: browser-small|name: browser-other|" -e "s|$work/a|$work/b|" \
    -e "s|{plugin: total}|{plugin: maximum_increase}|" "$work/small.yaml" > "$work/other.yaml"
"$cli" run --quiet "$work/small.yaml"
"$cli" run --quiet "$work/other.yaml"
"$cli" compare "$work/a" "$work/b" --out "$work/cmp" > "$work/compare.md"

flags=(--headless --no-sandbox --disable-gpu --disable-quic --no-first-run
       --disable-background-networking --disable-component-update --disable-sync
       --user-data-dir="$work/profile" --enable-logging=stderr --v=0 --allow-file-access-from-files)

check_page() {  # check_page PAGE NAME PATTERN...
  local page="$1" name="$2"; shift 2
  timeout 120 "$browser" "${flags[@]}" --dump-dom "file://$page" > "$work/$name.dom" 2> "$work/$name.log" ||
    fail "$name: chromium failed: $(tail -3 "$work/$name.log")"
  if grep -E "CONSOLE|Uncaught|ERR_FILE_NOT_FOUND|Failed to load resource" "$work/$name.log" \
       | grep -v "dbus" > "$work/$name.console"; then
    cat "$work/$name.console"; fail "$name: the browser logged console errors"
  fi
  for pattern in "$@"; do
    grep -q -- "$pattern" "$work/$name.dom" || fail "$name: '$pattern' is not in the DOM"
  done
  timeout 120 "$browser" "${flags[@]}" --window-size=1280,2200 --screenshot="$artifacts/$name.png" \
    "file://$page" 2> /dev/null || fail "$name: no screenshot"
  [ -s "$artifacts/$name.png" ] || fail "$name: empty screenshot"
  echo "ok: $name ($(grep -o '<svg' "$work/$name.dom" | wc -l) figures), screenshot $artifacts/$name.png"
}

check_page "$work/a/report.html" report \
  "Figure 2(b) — estimation" "Figure 3(b) — isolation" "Figure 4(b) — classification" \
  "id=\"tests-mean_suspect\"" "id=\"tests-mean_grid\"" "id=\"estimation\"" "id=\"runs\"" \
  "r over threshold" "r over size × threshold" "narrow-s1-laser" "window-s1-sonar" \
  "runs/narrow-s1-laser/conflict_gambino_best.png" \
  "runs/narrow-s1-laser/conflict_gambino_threshold=2.png" "config.yaml"
# 3 tests × 2 scores, 3 indicators × (scatter + r over the sweep), 6 runs.
[ "$(grep -o "<svg" "$work/report.dom" | wc -l)" -eq 18 ] || fail "report: expected 18 figures"
# Every picture the page links exists.
grep -o 'src="runs/[^"]*"' "$work/report.dom" | sed 's/src="//; s/"$//' | sort -u | while read -r img; do
  [ -f "$work/a/$img" ] || fail "report: links a missing picture $img"
done

check_page "$work/cmp/compare.html" compare \
  "Estimation — best Pearson r" "Isolation — best" "Classification — best FLD" "Verdict:" \
  "only in browser-small" "only in browser-other" "narrow × laser"
grep -q "Verdict:" "$work/compare.md" || fail "compare.md has no verdict"
echo "PASSED"
