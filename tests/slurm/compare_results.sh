#!/usr/bin/env bash
# compare_results.sh WHOLE MERGED: exit 0 if the merged folder holds the same
# files as the whole run's, byte for byte, except the wall times a run
# measures (docs/cluster.md, "What is byte-identical"): the values of
# "seconds" in manifest.json and the sum of them in report.html's sentence
# "N runs took X s in all". Prints the first difference otherwise.
set -euo pipefail
whole="$1"; merged="$2"
status=0
diff <(cd "$whole" && find . -type f | sort) <(cd "$merged" && find . -type f | sort) ||
  { echo "compare: the folders hold different files" >&2; exit 1; }
while IFS= read -r f; do
  case "$f" in
    ./manifest.json)
      cmp -s <(sed -E 's/"seconds": [-0-9.e+]+/"seconds": S/' "$whole/$f") \
             <(sed -E 's/"seconds": [-0-9.e+]+/"seconds": S/' "$merged/$f") ||
        { echo "compare: $f differs (beyond runs[].seconds)" >&2; status=1; } ;;
    ./report.html)
      cmp -s <(sed -E 's/runs took [0-9.]+ s in all/runs took S s in all/' "$whole/$f") \
             <(sed -E 's/runs took [0-9.]+ s in all/runs took S s in all/' "$merged/$f") ||
        { echo "compare: $f differs (beyond the wall-time sentence)" >&2; status=1; } ;;
    *) cmp "$whole/$f" "$merged/$f" || status=1 ;;
  esac
done < <(cd "$whole" && find . -type f | sort)
exit $status
