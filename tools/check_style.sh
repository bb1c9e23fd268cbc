#!/usr/bin/env bash
# The style checks of the test command (tools/bootstrap.sh check, and step 0
# of tools/bootstrap.sh test; docs/testing.md):
#
#   1. clang-format: every C++ file git tracks is formatted as the root
#      .clang-format says (no file is changed; the differences are printed);
#   2. clang-tidy: the checks of .clang-tidy (and tests/.clang-tidy) over
#      every translation unit of BUILD_DIR's compile_commands.json that lies
#      in this repository, with zero findings.
#
# Usage: tools/check_style.sh [BUILD_DIR]   (default build/release, which
# the release preset configures with CMAKE_EXPORT_COMPILE_COMMANDS).
# Exit 0 when both are clean, 1 with the findings listed otherwise.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
build_dir="${1:-build/release}"

format="$(command -v clang-format-14 || command -v clang-format || true)"
tidy_runner="$(command -v run-clang-tidy-14 || command -v run-clang-tidy || true)"
tidy="$(command -v clang-tidy-14 || command -v clang-tidy || true)"
if [ -z "$format" ] || [ -z "$tidy_runner" ] || [ -z "$tidy" ]; then
  echo "check_style: clang-format and clang-tidy are needed (Debian: clang-format clang-tidy)" >&2
  exit 2
fi
if [ ! -f "$build_dir/compile_commands.json" ]; then
  echo "check_style: $build_dir/compile_commands.json is missing: configure with" \
       "'cmake --preset release' first" >&2
  exit 2
fi

status=0
echo "check_style: clang-format ($("$format" --version | sed 's/.*version //'))"
mapfile -t sources < <(git ls-files '*.cpp' '*.hpp' '*.h' '*.cc')
if ! "$format" --dry-run --Werror "${sources[@]}" 2> "$build_dir/clang-format.log"; then
  files="$(grep -o '^[^:]*:[0-9]*:[0-9]*: error' "$build_dir/clang-format.log" | cut -d: -f1 |
           sort -u)"
  echo "check_style: clang-format: these files differ from .clang-format" \
       "(fix: clang-format -i FILE):" >&2
  printf '  %s\n' $files >&2
  status=1
fi

echo "check_style: clang-tidy over $build_dir/compile_commands.json"
root="$(pwd)"
# Translation units of this repository (not generated files in the build tree).
"$tidy_runner" -p "$build_dir" -clang-tidy-binary "$tidy" -quiet -j "$(nproc)" \
    "^$root/(core|plugins|sensors|tools|tests|examples)/" > "$build_dir/clang-tidy.log" 2>&1 || true
if grep -qE '(warning|error):' "$build_dir/clang-tidy.log"; then
  echo "check_style: clang-tidy findings (full log: $build_dir/clang-tidy.log):" >&2
  grep -E '(warning|error):' "$build_dir/clang-tidy.log" | sed 's/\x1b\[[0-9;]*m//g' | sort -u >&2
  status=1
fi
[ "$status" -eq 0 ] && echo "check_style: clean"
exit "$status"
