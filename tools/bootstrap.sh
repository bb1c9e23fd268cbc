#!/usr/bin/env bash
# The two set-up commands of the README, for a fresh Debian 12 machine:
#
#   tools/bootstrap.sh run [CONFIG] [-- run options]   install, build, run the main job
#   tools/bootstrap.sh test                            install, build, run every test
#   tools/bootstrap.sh bench [FILTER]                  install, build, run every benchmark
#
# Both install the Debian packages the project needs (apt-get; nothing else is
# downloaded), configure with the CMake presets and build. `run` then runs
# CONFIG (default: configs/examples/hallways.yaml, the simulated hallways,
# which needs nothing outside the repository). `test` runs the whole suite in
# the release build, the sharded run on a one-node Slurm started for the test
# (tests/slurm/run_slurm_test.sh: root only, installs slurm-wlm and munge),
# then the core and sensor-model tests again under ASan/UBSan (preset
# asan-core: labels core and sensor).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

PACKAGES=(cmake ninja-build g++ libeigen3-dev libyaml-cpp-dev libboost-dev libcli11-dev
          libfmt-dev nlohmann-json3-dev libpng-dev zlib1g-dev libssl-dev libtbb-dev libgtest-dev
          libbenchmark-dev)
# The test command also opens the HTML report in a headless browser.
TEST_PACKAGES=(chromium)
# The benchmarks also compare with MRPT's occupancy grid (bench_mrpt).
BENCH_PACKAGES=(libmrpt-maps-dev libmrpt-obs-dev)

install_packages() {  # install_packages [EXTRA_PACKAGE...]
  local missing=()
  for p in "${PACKAGES[@]}" "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "bootstrap: installing ${missing[*]}"
  local sudo=()
  [ "$(id -u)" -eq 0 ] || sudo=(sudo)
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -qq
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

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
  test)
    install_packages "${TEST_PACKAGES[@]}"
    build release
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
    ctest --preset asan-core -j "$(nproc)"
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
    echo "usage: tools/bootstrap.sh run [CONFIG] [-- run options] | tools/bootstrap.sh test | tools/bootstrap.sh bench [FILTER]" >&2
    exit 2
    ;;
esac
