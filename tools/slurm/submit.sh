#!/usr/bin/env bash
# Submits a config as a Slurm job array of N shards and a merge job that runs
# when every shard succeeded (docs/cluster.md):
#
#   tools/slurm/submit.sh CONFIG N [--results DIR] [--out DIR] [--data-dir DIR]
#                         [--dsconflict PATH] [-- SBATCH_OPTION...]
#
#   --results DIR     the shard folders DIR/shard-0000 … (default:
#                     results/<config name>-shards); must be on a path every
#                     node sees (a shared file system)
#   --out DIR         the merged result folder (default: results/<config name>)
#   --data-dir DIR    passed to every shard (${data_dir} of the config)
#   --dsconflict PATH the program (default: dsconflict on PATH, else this
#                     tree's build/release/tools/dsconflict/dsconflict)
#   after --           options for both sbatch calls (e.g. --partition=short,
#                     --account=lab); per-shard resources go in
#                     DSC_SHARD_SBATCH (e.g. "--cpus-per-task=4 --mem=2G
#                     --time=01:00:00"), the merge's in DSC_MERGE_SBATCH.
#
# Every path is made absolute here: the jobs run on other nodes, from the
# folder sbatch was called in. Each shard runs with --resume, so submitting
# the same command again after a preemption or a failed shard reruns only the
# shards whose folders are not complete. Prints the two job ids.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"

usage() { sed -n '2,20p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//' >&2; exit 2; }
[ $# -ge 2 ] || usage
config="$1"; count="$2"; shift 2
[[ "$count" =~ ^[1-9][0-9]*$ ]] || { echo "submit.sh: N must be a positive integer, got '$count'" >&2; exit 2; }
[ -f "$config" ] || { echo "submit.sh: $config: no such config file" >&2; exit 2; }
config="$(realpath "$config")"
name="$(basename "$config")"; name="${name%.*}"
results="results/$name-shards"; out="results/$name"; data_dir=""; program=""
while [ $# -gt 0 ]; do
  case "$1" in
    --results) results="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --data-dir) data_dir="$(realpath "$2")"; shift 2 ;;
    --dsconflict) program="$2"; shift 2 ;;
    --) shift; break ;;
    *) echo "submit.sh: unknown option '$1'" >&2; usage ;;
  esac
done
if [ -z "$program" ]; then
  program="$(command -v dsconflict || true)"
  [ -n "$program" ] || program="$here/../../build/release/tools/dsconflict/dsconflict"
fi
[ -x "$program" ] || { echo "submit.sh: $program is not an executable dsconflict" >&2; exit 2; }
program="$(realpath "$program")"
mkdir -p "$results" "$(dirname "$out")"
results="$(realpath "$results")"; out="$(realpath -m "$out")"
mkdir -p "$results/logs"

# Word-split on purpose: the resource options are a list of sbatch options.
# shellcheck disable=SC2206
shard_opts=(${DSC_SHARD_SBATCH:-})
# shellcheck disable=SC2206
merge_opts=(${DSC_MERGE_SBATCH:-})
array_id="$(sbatch --parsable --job-name="dsc-$name" --array="0-$((count - 1))" \
  --output="$results/logs/shard-%a.out" "${shard_opts[@]}" "$@" \
  "$here/shard.sbatch" "$program" "$config" "$count" "$results" "$data_dir")"
array_id="${array_id%%;*}"
merge_id="$(sbatch --parsable --job-name="dsc-$name-merge" --dependency="afterok:$array_id" \
  --output="$results/logs/merge.out" "${merge_opts[@]}" "$@" \
  "$here/merge.sbatch" "$program" "$out" "$results" "$count")"
merge_id="${merge_id%%;*}"
echo "shards: job $array_id (array 0-$((count - 1)), folders $results/shard-NNNN)"
echo "merge:  job $merge_id (after the shards succeed; result $out)"
