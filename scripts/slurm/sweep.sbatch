#!/usr/bin/env bash
# One study on a Slurm cluster: each task of a job array runs one shard of the sweep, and a
# job started after them merges the shards (scripts/slurm/submit submits both).
#
#   sbatch --array=1-K [SBATCH_OPTION ...] scripts/slurm/sweep.sbatch [--mrcov BIN] [--shards K] \
#       STUDY.json [--seeds N] [--out DIR] [PATH=VALUE ...]
#   sbatch --dependency=afterok:ARRAY_JOB_ID [SBATCH_OPTION ...] scripts/slurm/sweep.sbatch \
#       [--mrcov BIN] --merge STUDY.json [--seeds N] [--out DIR] [PATH=VALUE ...]
#
# Array task I runs `mrcov sweep ... --shard I/K` (shards are numbered from 1, like the tasks of
# --array=1-K) with --threads set to the CPUs Slurm gave the task (--cpus-per-task, 1 by
# default); the merge job runs `mrcov merge` with the same study arguments (but
# --memory-limit), which it needs to check that the shards are of that study. K is the array's
# task count; --shards K reruns some shards of a K-way split alone (sbatch --array=3,5 ...
# --shards 8).
#
# mrcov is BIN, else $MRCOV, else build/release/mrcov under the folder sbatch was run from.
# Relative paths are taken from that folder too (where the jobs start), so the study, the
# binary and DIR must be on a file system every node sees, and every node must run the same
# build (`mrcov merge` refuses shards of another).
#
# Exit codes: mrcov's (0 done, 1 failed, 2 bad input, 128 + signal if stopped); 2 with a
# message for a bad use of this script.
#SBATCH --job-name=mrcov-sweep
#SBATCH --cpus-per-task=1
set -euo pipefail

fail() {
  echo "sweep.sbatch: $*" >&2
  exit 2
}

mrcov=${MRCOV:-${SLURM_SUBMIT_DIR:-.}/build/release/mrcov}
shards=""
merge=0
while [ $# -gt 0 ]; do
  case "$1" in
    --mrcov) [ $# -ge 2 ] || fail "--mrcov needs a path"; mrcov=$2; shift 2 ;;
    --shards) [ $# -ge 2 ] || fail "--shards needs a count"; shards=$2; shift 2 ;;
    --merge) merge=1; shift ;;
    *) break ;;
  esac
done
[ $# -ge 1 ] || fail "no study: expected STUDY.json [--seeds N] [--out DIR] [PATH=VALUE ...]"
for arg in "$@"; do
  case "$arg" in
    --shard | --shard=* | --threads | --threads=*)
      fail "$arg: the shard and the thread count come from Slurm, not the arguments" ;;
  esac
done
[ -x "$mrcov" ] || fail "no mrcov binary at $mrcov (build it, or pass --mrcov BIN or set MRCOV)"

if [ $merge -eq 1 ]; then
  # --memory-limit bounds the runs; a merge runs none and does not take it.
  study=()
  while [ $# -gt 0 ]; do
    case "$1" in
      --memory-limit) shift 2 || shift ;;
      --memory-limit=*) shift ;;
      *) study+=("$1"); shift ;;
    esac
  done
  echo "sweep.sbatch: job ${SLURM_JOB_ID:-?} on $(hostname): mrcov merge ${study[*]}" >&2
  exec "$mrcov" merge "${study[@]}"
fi

[ -n "${SLURM_ARRAY_TASK_ID:-}" ] ||
  fail "not an array task: submit with sbatch --array=1-K (or --merge for the merge job)"
task=$SLURM_ARRAY_TASK_ID
if [ -z "$shards" ]; then
  # Without --shards the array must be exactly 1-K, so that task I is shard I of K.
  shards=${SLURM_ARRAY_TASK_COUNT:?}
  if [ "${SLURM_ARRAY_TASK_MIN:-}" != 1 ] || [ "${SLURM_ARRAY_TASK_MAX:-}" != "$shards" ]; then
    fail "array ${SLURM_ARRAY_TASK_MIN:-?}-${SLURM_ARRAY_TASK_MAX:-?} of $shards tasks:" \
      "expected --array=1-K, or --shards K for some shards of a K-way split"
  fi
fi
[[ "$shards" =~ ^[1-9][0-9]{0,4}$ ]] || fail "--shards $shards: expected a shard count from 1 to 10000"
if [ "$task" -lt 1 ] || [ "$task" -gt "$shards" ]; then
  fail "array task $task: expected 1 to $shards (shard I of K is task I)"
fi
threads=${SLURM_CPUS_PER_TASK:-1}
echo "sweep.sbatch: job ${SLURM_JOB_ID:-?} on $(hostname): shard $task/$shards," \
  "$threads threads: mrcov sweep $*" >&2
exec "$mrcov" sweep "$@" --shard "$task/$shards" --threads "$threads"
