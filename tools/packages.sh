# Sourced by tools/bootstrap.sh and tools/fuzz.sh: the Debian packages the
# project needs and install_packages, which installs the missing ones with
# apt-get (as root or through sudo; nothing else is downloaded).

PACKAGES=(cmake ninja-build g++ libyaml-cpp-dev libboost-dev libcli11-dev
          libfmt-dev nlohmann-json3-dev libpng-dev zlib1g-dev libssl-dev libtbb-dev libgtest-dev
          libbenchmark-dev)
# The test command also opens the HTML report in a headless browser.
TEST_PACKAGES=(chromium)
# The style checks (tools/check_style.sh, part of the test command).
CHECK_PACKAGES=(clang-format clang-tidy)
# The benchmarks also compare with MRPT's occupancy grid (bench_mrpt).
BENCH_PACKAGES=(libmrpt-maps-dev libmrpt-obs-dev)
# The libFuzzer targets (tools/fuzz.sh) are built with Debian's clang 14 and
# its sanitizer and libFuzzer runtimes.
FUZZ_PACKAGES=(clang-14 libclang-rt-14-dev)

install_packages() {  # install_packages [EXTRA_PACKAGE...]
  local missing=()
  for p in "${PACKAGES[@]}" "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "install: installing ${missing[*]}"
  local sudo=()
  [ "$(id -u)" -eq 0 ] || sudo=(sudo)
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -qq
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
}
