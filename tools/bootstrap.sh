#!/usr/bin/env bash
# The two set-up commands of the README, for a fresh Debian 12 machine:
#
#   tools/bootstrap.sh run [CONFIG] [-- run options]   install, build, run the main job
#   tools/bootstrap.sh test                            install, build, run every test
#   tools/bootstrap.sh bench [FILTER]                  install, build, run every benchmark
#   tools/bootstrap.sh check                           install, build, check format and tidy
#
# Both install the Debian packages the project needs (apt-get; nothing else is
# downloaded), configure with the CMake presets and build. `run` then runs
# CONFIG (default: configs/examples/hallways.yaml, the simulated hallways,
# which needs nothing outside the repository). `test` runs (docs/testing.md):
#   0. the style checks (tools/check_style.sh: clang-format, clang-tidy);
#   1. the whole suite in the release build (preset release);
#   2. the whole suite again under ASan/UBSan (preset asan; not built there:
#      the benchmarks and the plugin SDK test);
#   3. the parallel-run tests under ThreadSanitizer (preset tsan);
#   4. every libFuzzer target for 30 s (tools/fuzz.sh 30; clang 14);
#   and, after step 1, sharded runs on a one-node Slurm started for the test
#   (tests/slurm/run_slurm_test.sh: root only, installs slurm-wlm and munge).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

source tools/packages.sh  # PACKAGES, TEST_/BENCH_/FUZZ_PACKAGES, install_packages

build() {  # build PRESET
  cmake --preset "$1" >/dev/null
  cmake --build --preset "$1" -j "$(nproc)"
}

cmd="${1:-}"
[ $# -gt 0 ] && shift
case "$cmd" in
  run)
    install_packages
    build release
    config="configs/examples/hallways.yaml"
    if [ $# -gt 0 ] && [ "$1" != "--" ]; then config="$1"; shift; fi
    [ "${1:-}" = "--" ] && shift
    exec build/release/tools/dsconflict/dsconflict run "$config" "$@"
    ;;
  check)
    install_packages "${CHECK_PACKAGES[@]}"
    build release
    tools/check_style.sh build/release
    ;;
  test)
    install_packages "${TEST_PACKAGES[@]}" "${CHECK_PACKAGES[@]}"
    build release
    tools/check_style.sh build/release
    ctest --preset release -j "$(nproc)"
    # Sharded runs on a real one-node Slurm (installs slurm-wlm and munge;
    # needs root; exit 77 = cannot run here, the reason printed).
    slurm_rc=0
    tests/slurm/run_slurm_test.sh build/release || slurm_rc=$?
    if [ "$slurm_rc" -eq 77 ]; then
      echo "bootstrap: WARNING: the Slurm test did not run (reason above)" >&2
    elif [ "$slurm_rc" -ne 0 ]; then
      exit "$slurm_rc"
    fi
    build asan
    ctest --preset asan -j "$(nproc)"
    build tsan
    ctest --preset tsan -j "$(nproc)"
    tools/fuzz.sh 30
    ;;
  bench)
    # Every Google Benchmark program of the release build, one after the
    # other (FILTER: --benchmark_filter of each). Timings are only meaningful
    # on an otherwise idle machine; each program prints the machine's load.
    install_packages "${BENCH_PACKAGES[@]}"
    build release
    for b in build/release/tests/bench/bench_*; do
      [ -x "$b" ] || continue
      echo "== $b"
      if [ $# -gt 0 ]; then "$b" --benchmark_filter="$1"; else "$b"; fi
    done
    ;;
  *)
    echo "usage: tools/bootstrap.sh run [CONFIG] [-- run options] | test | bench [FILTER] | check" >&2
    exit 2
    ;;
esac
