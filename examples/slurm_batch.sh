#!/usr/bin/env bash
# Runs an isoemp batch manifest on a Slurm cluster: one array task per shard, then one
# dependent job that collects the shards into summary.csv and index.html.
#
#   examples/slurm_batch.sh MANIFEST [SHARDS] [-- extra isoemp batch options]
#
# Submits `sbatch --array=0-(SHARDS-1)` of this script; each task runs
#   isoemp batch MANIFEST --shard $SLURM_ARRAY_TASK_ID/SHARDS --threads $SLURM_CPUS_PER_TASK
# and a job that waits for all of them (afterany: a failed job still gets its row) runs
#   isoemp batch MANIFEST --collect
# The results folder must be on a file system every node sees. A rerun skips what is done.
# Environment: ISOEMP (the isoemp binary, default `isoemp` on PATH), SBATCH_OPTIONS (added to
# both sbatch calls, e.g. "--partition=cpu --time=04:00:00 --cpus-per-task=8").
set -euo pipefail

isoemp="${ISOEMP:-isoemp}"

if [ "${1:-}" = "--task" ]; then
  # Inside one array task: shard = task id, of SHARDS.
  manifest="$2"
  shards="$3"
  shift 3
  [ "${1:-}" = "--" ] && shift
  task="${SLURM_ARRAY_TASK_ID:?not inside a Slurm array task}"
  if [ "$task" -lt 0 ] || [ "$task" -ge "$shards" ]; then
    echo "slurm_batch.sh: task $task outside the array 0-$((shards - 1))" >&2
    exit 2
  fi
  exec "$isoemp" batch "$manifest" --shard "$task/$shards" --jobs 1 \
    --threads "${SLURM_CPUS_PER_TASK:-0}" "$@"
fi

if [ "${1:-}" = "--collect" ]; then
  manifest="$2"
  shift 2
  [ "${1:-}" = "--" ] && shift
  exec "$isoemp" batch "$manifest" --collect "$@"
fi

if [ $# -lt 1 ] || [ "${1:-}" = "-h" ] || [ "${1:-}" = "--help" ]; then
  sed -n '2,16p' "$0" | sed 's/^# \{0,1\}//'
  exit 2
fi
manifest="$1"
shards="${2:-8}"
shift $(($# >= 2 ? 2 : 1))
[ "${1:-}" = "--" ] && shift
if ! [[ "$shards" =~ ^[1-9][0-9]*$ ]]; then
  echo "slurm_batch.sh: SHARDS must be a positive integer, got '$shards'" >&2
  exit 2
fi
# Check the manifest here, before anything is queued: a bad one stops with exit status 2.
"$isoemp" batch "$manifest" --list "$@" >/dev/null

# shellcheck disable=SC2086
array_id=$(sbatch --parsable ${SBATCH_OPTIONS:-} --job-name=isoemp-batch \
  --array="0-$((shards - 1))" "$0" --task "$manifest" "$shards" -- "$@")
array_id="${array_id%%;*}"
# shellcheck disable=SC2086
collect_id=$(sbatch --parsable ${SBATCH_OPTIONS:-} --job-name=isoemp-collect \
  --dependency="afterany:$array_id" "$0" --collect "$manifest" -- "$@")
echo "submitted array job $array_id ($shards shards) and collect job ${collect_id%%;*}"
