#!/usr/bin/env bash
# A suite swept as a Slurm job array of N shards, and a merge job that runs when every shard
# has succeeded (afterok). Run from a checkout on the cluster's shared file system.
#   scripts/sweep-slurm.sh SUITE N OUTDIR [evaluate options...]
#   e.g. scripts/sweep-slurm.sh holes 12 /scratch/$USER/holes --instances 6
# Array task K runs `castbench evaluate --suite SUITE --shard K/N --out OUTDIR`; the merge job
# writes OUTDIR/SUITE.jsonl. SBATCH_OPTS adds sbatch options (partition, time, account...);
# DRY_RUN=1 prints the two sbatch commands instead of submitting them.
set -euo pipefail
if [ $# -lt 3 ]; then
  sed -n '2,10p' "$0" >&2
  exit 2
fi
SUITE=$1 N=$2 OUT=$3
shift 3
BIN=${CASTBENCH:-$(cd "$(dirname "$0")/.." && pwd)/build/apps/castbench}
[[ $N =~ ^[1-9][0-9]*$ ]] || { echo "sweep-slurm: N must be a positive integer, found '$N'" >&2; exit 2; }
mkdir -p "$OUT/logs"
args=$(printf ' %q' "$@")
eval_cmd="$(printf %q "$BIN") evaluate --suite $(printf %q "$SUITE") --shard \${SLURM_ARRAY_TASK_ID}/$N --out $(printf %q "$OUT") --quiet$args"
shards=""
for k in $(seq 0 $((N - 1))); do shards+=" $(printf %q "$OUT/$SUITE.shard${k}of$N.jsonl")"; done
merge_cmd="$(printf %q "$BIN") merge $(printf %q "$OUT/$SUITE.jsonl")$shards"
# shellcheck disable=SC2206
opts=(${SBATCH_OPTS:-})
array=(sbatch --parsable "${opts[@]}" --job-name "castbench-$SUITE" --array "0-$((N - 1))"
  --cpus-per-task "${CASTBENCH_THREADS:-1}" --output "$OUT/logs/shard-%a.log"
  --export "ALL,CASTBENCH_THREADS=${CASTBENCH_THREADS:-1}" --wrap "$eval_cmd")
if [ -n "${DRY_RUN:-}" ]; then
  printf '%q ' "${array[@]}"
  echo
  echo "sbatch --dependency afterok:JOBID --job-name castbench-$SUITE-merge --output $OUT/logs/merge.log --wrap \"$merge_cmd\""
  exit 0
fi
command -v sbatch >/dev/null || { echo "sweep-slurm: sbatch not found (Slurm: apt-get install slurm-client)" >&2; exit 2; }
job=$("${array[@]}")
job=${job%%;*}
merge=$(sbatch --parsable "${opts[@]}" --dependency "afterok:$job" --job-name "castbench-$SUITE-merge" \
  --output "$OUT/logs/merge.log" --wrap "$merge_cmd")
echo "sweep-slurm: array job $job ($N shards), merge job ${merge%%;*} -> $OUT/$SUITE.jsonl"
