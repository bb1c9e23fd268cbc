#!/usr/bin/env bash
# tools/fuzz.sh [SECONDS]: builds the libFuzzer targets (preset fuzz: clang 14,
# ASan + UBSan; tests/fuzz) and runs each for SECONDS (default 30). Prints per
# target the executions, the corpus size and the findings; exits 1 on any
# finding (a crash, an exception other than dsc::Error, a leak, undefined
# behaviour, an input slower than 10 s or a process above 2 GB), naming the
# file that reproduces it:  build/fuzz/tests/fuzz/fuzz_X FILE. docs/testing.md.
#
#   DSC_FUZZ_TARGETS="fuzz_config fuzz_rig"  run only these targets
#   DSC_FUZZ_JOBS=N                          run N targets at a time (default 1)
#   DSC_DATA_DIR=DIR                         the real logs (default ../shared/data
#                                            beside the repository): the first
#                                            lines of each seed the CARMEN targets
#
# Seeds (build/fuzz/seeds/, regenerated each time): configs/examples and
# configs/real (config), configs/worlds (world), configs/rigs (rig), and what
# fuzz_make_seeds writes (dsclog, maps, CARMEN lines). The corpus each target
# grows is kept in build/fuzz/corpus/<target>/ for the next run; findings go
# to build/fuzz/findings/<target>/.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
source tools/packages.sh

seconds="${1:-30}"
case "$seconds" in
  '' | *[!0-9]*) echo "usage: tools/fuzz.sh [SECONDS]" >&2; exit 2 ;;
esac
targets=(${DSC_FUZZ_TARGETS:-fuzz_config fuzz_carmen fuzz_carmen_gz fuzz_dsclog fuzz_map_pgm
         fuzz_map_png fuzz_world fuzz_rig})
jobs="${DSC_FUZZ_JOBS:-1}"
data="${DSC_DATA_DIR:-../shared/data}"

install_packages "${FUZZ_PACKAGES[@]}"
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j "$(nproc)"

build=build/fuzz
bin="$build/tests/fuzz"
seeds="$build/seeds"
rm -rf "$seeds" "$build/tmp"
mkdir -p "$seeds" "$build/tmp" "$build/corpus" "$build/findings" "$build/logs"
"$bin/fuzz_make_seeds" . "$seeds"
mkdir -p "$seeds"/fuzz_config "$seeds"/fuzz_world "$seeds"/fuzz_rig
cp configs/examples/*.yaml configs/real/*.yaml "$seeds/fuzz_config/"
cp configs/worlds/*.yaml "$seeds/fuzz_world/"
cp configs/rigs/*.yaml "$seeds/fuzz_rig/"
if [ -d "$data" ]; then
  # 12 lines of each real CARMEN log (plain and gzip); the logs stay where they are.
  while IFS= read -r -d '' log; do
    name="$(basename "$log")"; name="${name%.gz}"
    if [[ "$log" == *.gz ]]; then zcat "$log" | head -n 12 >"$seeds/fuzz_carmen/$name" || true
    else head -n 12 "$log" >"$seeds/fuzz_carmen/$name"; fi
    gzip -c "$seeds/fuzz_carmen/$name" >"$seeds/fuzz_carmen_gz/$name.gz"
  done < <(find "$data" \( -name '*.clf' -o -name '*.log' -o -name '*.log.gz' \) -print0)
else
  echo "fuzz: no real logs in $data (DSC_DATA_DIR); CARMEN seeds are the generated ones only"
fi

# One target: fuzz_one NAME -> log in $build/logs/NAME.log, exit status of libFuzzer.
fuzz_one() {
  local t="$1"
  mkdir -p "$build/corpus/$t" "$build/findings/$t"
  TMPDIR="$PWD/$build/tmp" ASAN_OPTIONS="detect_leaks=1:abort_on_error=0" \
    UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1" \
    "$bin/$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$build/findings/$t/" \
    "$build/corpus/$t" "$seeds/$t" >"$build/logs/$t.log" 2>&1
}

echo "fuzz: ${#targets[@]} targets, $seconds s each, $jobs at a time"
declare -A status
running=()
for t in "${targets[@]}"; do
  [ -x "$bin/$t" ] || { echo "fuzz: unknown target $t" >&2; exit 2; }
  fuzz_one "$t" & running+=("$!:$t")
  if [ ${#running[@]} -ge "$jobs" ]; then
    entry="${running[0]}"; running=("${running[@]:1}")
    rc=0; wait "${entry%%:*}" || rc=$?; status["${entry#*:}"]=$rc
  fi
done
for entry in "${running[@]}"; do
  rc=0; wait "${entry%%:*}" || rc=$?; status["${entry#*:}"]=$rc
done

failed=0
printf '%-16s %12s %8s %10s  %s\n' target executions corpus "corpus KB" findings
for t in "${targets[@]}"; do
  log="$build/logs/$t.log"
  execs="$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)"
  files="$(find "$build/corpus/$t" -type f | wc -l)"
  kb="$(find "$build/corpus/$t" -type f -printf '%s\n' | awk '{s += $1} END {printf "%.0f", s / 1024}')"
  if [ "${status[$t]}" -eq 0 ]; then
    finding="none"
  else
    failed=1
    artifact="$(sed -n 's/.*Test unit written to \(.*\)$/\1/p' "$log" | tail -n 1)"
    kind="$(grep -m1 -oE 'ERROR: (AddressSanitizer|LeakSanitizer|UndefinedBehaviorSanitizer|libFuzzer): [a-z-]+|runtime error: .*|terminate called .*' "$log" || true)"
    finding="FINDING (exit ${status[$t]}): ${kind:-see $log}; reproduce: $bin/$t ${artifact:-?}; log: $log"
  fi
  printf '%-16s %12s %8s %10s  %s\n' "$t" "${execs:-?}" "$files" "$kb" "$finding"
done
exit "$failed"
