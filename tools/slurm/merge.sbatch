#!/usr/bin/env bash
# The merge job (submitted by tools/slurm/submit.sh after the array succeeded):
#   merge.sbatch DSCONFLICT OUT RESULTS N
# merges RESULTS/shard-0000 … shard-(N−1) into OUT; a missing or foreign
# shard folder is an error naming it (exit status 2).
#SBATCH --cpus-per-task=1
set -euo pipefail
program="$1"; out="$2"; results="$3"; count="$4"
parts=()
for ((i = 0; i < count; i++)); do parts+=("$(printf '%s/shard-%04d' "$results" "$i")"); done
exec "$program" merge "$out" "${parts[@]}"
