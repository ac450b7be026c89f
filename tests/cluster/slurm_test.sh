#!/usr/bin/env bash
# The sharded sweep on a real Slurm cluster, as a user runs it: a one-node cluster on this
# machine (scripts/slurm/cluster), a 3-task job array of shards and the merge job after it
# (scripts/slurm/submit), then the merged outputs against the unsharded sweep run here, with
# the comparisons of tests/studies/shard_cli_test.cc: runs.csv, summary.csv and summary.md (and
# the figures and replays) byte for byte, summary.json but its run_info, the tables printed,
# timing.csv's rows, a page written. Fails if the cluster does not come up, a job does not end
# COMPLETED, or an output differs.
#
#   slurm_test.sh MRCOV_BINARY SOURCE_DIR WORK_DIR
set -euo pipefail

[ $# -eq 3 ] || { echo "usage: $0 MRCOV_BINARY SOURCE_DIR WORK_DIR" >&2; exit 2; }
mrcov=$1
source_dir=$(cd "$2" && pwd)
mkdir -p "$3"
work=$(cd "$3" && pwd)
cluster=$source_dir/scripts/slurm/cluster
study=$source_dir/tests/cluster/slurm.json
# Passed on the command line rather than in the study file, to check that they reach the jobs.
study_args=("$study" --seeds 5 iterations=60)
jobs=20  # 2 points x 2 algorithms x 5 seeds
shards=3
job_timeout=300

fail() {
  echo "FAIL: $*" >&2
  exit 1
}

for tool in munged slurmctld slurmd sbatch squeue scontrol; do
  command -v "$tool" >/dev/null ||
    fail "$tool not found: this test needs the Debian packages slurmctld, slurmd, slurm-client" \
      "and munge (scripts/setup --with-slurm installs them)"
done
[ -x "$mrcov" ] || fail "no mrcov binary at $mrcov"
mrcov=$(cd "$(dirname "$mrcov")" && pwd)/$(basename "$mrcov")  # the test changes folder

tmp=$(mktemp -d "$work/slurm.XXXXXX")
# The cluster's folder holds Unix sockets, whose paths are short: a long build tree gets one
# under /tmp instead.
cluster_dir=$tmp/cluster
if [ ${#cluster_dir} -gt 80 ]; then cluster_dir=$(mktemp -d /tmp/mrcov-slurm.XXXXXX); fi

passed=0
cleanup() {
  local status=$?
  trap - EXIT INT TERM
  "$cluster" stop "$cluster_dir" || status=1
  if [ $status -eq 0 ] && [ $passed -eq 1 ]; then
    rm -rf "$tmp" "$cluster_dir"
  else
    echo "the test's files are kept in $tmp (the cluster's in $cluster_dir)" >&2
  fi
  exit $status
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

started=$SECONDS
"$cluster" start "$cluster_dir" || fail "the cluster did not come up"
export SLURM_CONF=$cluster_dir/slurm.conf
echo "cluster up in $((SECONDS - started)) s" >&2

# The jobs start in the folder sbatch runs in; their output goes to logs/.
cd "$tmp"
mkdir logs
read -r array merge < <(MRCOV=$mrcov "$source_dir/scripts/slurm/submit" "$shards" \
  --output="$tmp/logs/%x-%j.out" --error="$tmp/logs/%x-%j.err" -- \
  "${study_args[@]}" --out "$tmp/sharded") || fail "submit failed"
[ -n "${merge:-}" ] || fail "submit printed no job ids"

# The unsharded sweep, here, while the cluster runs the shards.
"$mrcov" sweep "${study_args[@]}" --out "$tmp/whole" >"$tmp/whole.out" 2>"$tmp/whole.err" ||
  fail "the unsharded sweep failed: $(cat "$tmp/whole.err")"

# scontrol keeps a finished job for MinJobAge (300 s by default): long enough to read its end.
states() { scontrol -o show job "$1" | grep -o 'JobState=[A-Z_]*' | cut -d= -f2; }
exit_codes() { scontrol -o show job "$1" | grep -o ' ExitCode=[0-9:]*' | cut -d= -f2; }
show_logs() {
  local log
  for log in "$tmp"/logs/*; do
    echo "--- $log" >&2
    cat "$log" >&2
  done
}
while :; do
  all=$(states "$array"; states "$merge") || fail "scontrol show job failed"
  # Done when no job is waiting, starting, running or finishing.
  if ! grep -qvE '^(COMPLETED|FAILED|CANCELLED|TIMEOUT|NODE_FAIL|OUT_OF_MEMORY|BOOT_FAIL|DEADLINE|PREEMPTED)$' \
    <<<"$all"; then
    break
  fi
  if [ $((SECONDS - started)) -gt $job_timeout ]; then
    scontrol -o show job "$array" >&2
    scontrol -o show job "$merge" >&2
    show_logs
    fail "the jobs did not end within $job_timeout s"
  fi
  sleep 1
done
echo "jobs done $((SECONDS - started)) s after the start" >&2

task_states=$(states "$array")
[ "$(wc -l <<<"$task_states")" -eq $shards ] ||
  fail "array job $array has $(wc -l <<<"$task_states") tasks, expected $shards"
if grep -qvx COMPLETED <<<"$task_states" || [ "$(states "$merge")" != COMPLETED ] ||
  grep -qvx 0:0 <<<"$(exit_codes "$array"; exit_codes "$merge")"; then
  scontrol -o show job "$array" >&2
  scontrol -o show job "$merge" >&2
  show_logs
  fail "a job did not complete: shards $(tr '\n' ' ' <<<"$task_states"), merge $(states "$merge")"
fi

# Each task ran its own shard, with the thread count Slurm gave it.
for i in $(seq $shards); do
  grep -q "shard $i/$shards, 1 threads" "$tmp"/logs/mrcov-sweep-*.err ||
    fail "no task ran shard $i/$shards"
  [ -f "$tmp/sharded/slurm/shard-$i-of-$shards/shard.json" ] ||
    fail "shard $i/$shards left no shard.json"
done

merged=$tmp/sharded/slurm
expected=$tmp/whole/slurm
# Byte for byte: runs.csv, summary.csv, summary.md, figures/ and replays/; the shards' folders
# are the merge's input, and the three files left out hold times and the run's facts, which
# the checks below take apart.
diff -r -x 'shard-*' -x summary.json -x timing.csv -x index.html "$merged" "$expected" >&2 ||
  fail "the merge differs from the unsharded sweep"
for file in runs.csv summary.csv summary.md; do
  [ -s "$merged/$file" ] || fail "the merge wrote no $file"
done
cmp "$tmp"/logs/mrcov-merge-"$merge".out "$tmp/whole.out" ||
  fail "the tables the merge printed differ from the unsharded sweep's"
python3 - "$merged/summary.json" "$expected/summary.json" "$shards" "$jobs" <<'EOF' ||
import json, sys
merged, expected = (json.load(open(f)) for f in sys.argv[1:3])
info = merged.pop("run_info")
expected.pop("run_info")
assert merged == expected, "summary.json but run_info differs"
assert info["shards"] == int(sys.argv[3]), f"run_info.shards: {info['shards']}"
assert info["runs"] == int(sys.argv[4]), f"run_info.runs: {info['runs']}"
EOF
  fail "summary.json: the merge differs from the unsharded sweep"
[ -f "$merged/index.html" ] || fail "the merge wrote no page"
# timing.csv: the same rows (point, algorithm, seed); only the times differ.
cmp <(cut -d, -f1-3 "$merged/timing.csv") <(cut -d, -f1-3 "$expected/timing.csv") ||
  fail "timing.csv: the merge's rows differ from the unsharded sweep's"

passed=1
echo "slurm_test: $shards shards on Slurm merged into the unsharded sweep's outputs" \
  "($((SECONDS - started)) s)"
