#!/usr/bin/env bash
# One shard of a job array (submitted by tools/slurm/submit.sh; docs/cluster.md):
#   shard.sbatch DSCONFLICT CONFIG N RESULTS [DATA_DIR]
# runs shard $SLURM_ARRAY_TASK_ID of N into RESULTS/shard-NNNN with --resume
# (a complete folder from an earlier submission is kept), on the CPUs Slurm
# gave the task.
#SBATCH --cpus-per-task=1
set -euo pipefail
program="$1"; config="$2"; count="$3"; results="$4"; data_dir="${5:-}"
index="${SLURM_ARRAY_TASK_ID:?not run as a Slurm array task}"
args=(run "$config" --shard "$index/$count" --out "$(printf '%s/shard-%04d' "$results" "$index")"
      --resume --jobs "${SLURM_CPUS_PER_TASK:-1}")
[ -n "$data_dir" ] && args+=(--data-dir "$data_dir")
exec "$program" "${args[@]}"
