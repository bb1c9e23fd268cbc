#!/usr/bin/env bash
# The sharded run on a real Slurm (docs/cluster.md, "Testing on a real Slurm"):
#
#   tests/slurm/run_slurm_test.sh BUILD_DIR
#
# Installs slurm-wlm and munge (apt-get), writes a one-node slurm.conf for
# this host under a temporary folder (no systemd, no cgroups: proctrack
# linuxproc, task none), starts munged, slurmctld and slurmd directly, submits
# a small config with tools/slurm/submit.sh as an array of 3 shards plus the
# merge job, and checks that the merged folder equals an unsharded run's
# (tests/slurm/compare_results.sh); then submits again and checks that no
# shard ran again (--resume) and the new merge is the same. Every daemon it started is stopped by its
# pid on exit, also on failure. Needs root (the daemons run as root). Exit 0:
# passed; 1: failed (the daemons' logs are printed); 77: cannot run here (not
# root), with the reason on stderr.
set -euo pipefail
build="$(realpath "${1:?usage: run_slurm_test.sh BUILD_DIR}")"
src="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
dsc="$build/tools/dsconflict/dsconflict"
[ -x "$dsc" ] || { echo "slurm test: $dsc is not built" >&2; exit 1; }
if [ "$(id -u)" -ne 0 ]; then
  echo "slurm test: NOT RUN: needs root (slurmd and slurmctld run as root here)" >&2
  exit 77
fi
started=$SECONDS

missing=()
for p in slurm-wlm munge; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "slurm test: installing ${missing[*]}"
  env DEBIAN_FRONTEND=noninteractive apt-get update -qq
  env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

work="$(mktemp -d /tmp/dsc-slurm-test.XXXXXX)"
chmod 700 "$work"
pids=()
cleanup() {
  local rc=$?
  if [ -n "${SLURM_CONF:-}" ]; then scancel --full --quiet --user=root 2>/dev/null || true; fi
  # Stop the daemons this script started, newest first, by pid.
  for ((i = ${#pids[@]} - 1; i >= 0; i--)); do kill "${pids[i]}" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
  done
  if [ $rc -ne 0 ]; then
    for log in munged.stderr munged.log slurmctld.stderr slurmctld.log slurmd.stderr slurmd.log \
               shards/logs/shard-0.out shards/logs/merge.out; do
      [ -s "$work/$log" ] && { echo "---- $log (last 30 lines)"; tail -n 30 "$work/$log"; }
    done
  fi
  rm -rf "$work"
  exit $rc
}
trap cleanup EXIT
trap 'exit 1' INT TERM

# munge: a key and a socket of our own.
mungekey --create --keyfile "$work/munge.key" --force
chmod 600 "$work/munge.key"
munged --foreground --force --key-file="$work/munge.key" --socket="$work/munge.socket" \
  --pid-file="$work/munged.pid" --log-file="$work/munged.log" --seed-file="$work/munged.seed" \
  >"$work/munged.stderr" 2>&1 &
pids+=($!)

host="$(hostname -s)"
cpus="$(nproc)"
port=$((20000 + RANDOM % 20000))
mkdir -p "$work/state" "$work/spool"
cat > "$work/slurm.conf" <<CONF
ClusterName=dsctest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
AuthType=auth/munge
AuthInfo=socket=$work/munge.socket
CredType=cred/munge
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
ReturnToService=2
MinJobAge=600
KillWait=5
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$work/slurm.conf"
slurmctld -D -i -f "$SLURM_CONF" >"$work/slurmctld.stderr" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" -N "$host" >"$work/slurmd.stderr" 2>&1 &
pids+=($!)

wait_for() {  # wait_for SECONDS DESCRIPTION COMMAND...: until COMMAND succeeds
  local limit=$1 what=$2; shift 2
  for _ in $(seq $((limit * 5))); do "$@" >/dev/null 2>&1 && return 0; sleep 0.2; done
  echo "slurm test: FAILED: $what did not happen within $limit s" >&2
  return 1
}
node_idle() { sinfo -h -N -o '%T' | grep -qx 'idle'; }
wait_for 60 "the node coming up idle (slurmctld and slurmd)" node_idle

# A small config: one hallway, two seeds, two sensors (four runs), few points.
cat > "$work/small.yaml" <<YAML
name: slurm_small
sensors:
  - {name: sonar, plugin: sonar_cone, params: {max_range: 6.5}}
  - {name: laser, plugin: laser_beam, params: {max_range: 8.0}}
indicators:
  - {plugin: total}
  - {plugin: gambino, params: {threshold: [1, 2]}}
runs:
  - {name: narrow, world: '$src/configs/worlds/narrow.yaml', seeds: [1, 2]}
sampling: {first_m: 1.0, every_m: 0.5, count: 3}
YAML
"$dsc" run --quiet "$work/small.yaml" --out "$work/whole"

# Resources per shard and options for both jobs as docs/cluster.md shows them.
DSC_SHARD_SBATCH="--cpus-per-task=1 --time=00:05:00" DSC_MERGE_SBATCH="--time=00:05:00" \
  "$src/tools/slurm/submit.sh" "$work/small.yaml" 3 --results "$work/shards" --out "$work/merged" \
  --dsconflict "$dsc" -- --partition=test | tee "$work/submit.out"
merge_id="$(sed -n 's/^merge: *job \([0-9]*\).*/\1/p' "$work/submit.out")"
merge_done() { [ -z "$(squeue -h -j "$merge_id" 2>/dev/null)" ]; }
wait_for 120 "the merge job $merge_id finishing" merge_done
state="$(scontrol show job "$merge_id" | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p')"
if [ "$state" != "COMPLETED" ]; then
  echo "slurm test: FAILED: merge job $merge_id ended $state" >&2
  exit 1
fi
"$src/tests/slurm/compare_results.sh" "$work/whole" "$work/merged"

# Resume: the same submission again reruns no shard (their folders are
# complete: each log says so, the manifests are untouched) and merges again.
before="$(sha256sum "$work"/shards/shard-*/manifest.json)"
"$src/tools/slurm/submit.sh" "$work/small.yaml" 3 --results "$work/shards" --out "$work/merged" \
  --dsconflict "$dsc" | tee "$work/submit.out"
merge_id="$(sed -n 's/^merge: *job \([0-9]*\).*/\1/p' "$work/submit.out")"
wait_for 120 "the second merge job $merge_id finishing" merge_done
state="$(scontrol show job "$merge_id" | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p')"
[ "$state" = "COMPLETED" ] || { echo "slurm test: FAILED: merge job $merge_id ended $state" >&2; exit 1; }
for i in 0 1 2; do
  grep -q "already complete for this shard $i/3; not run again" "$work/shards/logs/shard-$i.out" ||
    { echo "slurm test: FAILED: shard $i ran again on resubmission" >&2; exit 1; }
done
[ "$before" = "$(sha256sum "$work"/shards/shard-*/manifest.json)" ] ||
  { echo "slurm test: FAILED: a shard folder changed on resubmission" >&2; exit 1; }
"$src/tests/slurm/compare_results.sh" "$work/whole" "$work/merged"
echo "slurm test: passed in $((SECONDS - started)) s: 3 shards + merge on Slurm $(sinfo -V | cut -d' ' -f2) equal the unsharded run; resubmitted, no shard ran again"
