#!/usr/bin/env bash
# A suite swept as N shards with GNU parallel on one machine (or several: pass parallel's
# --sshlogin through PARALLEL_OPTS), then merged into the unsharded order.
#   scripts/sweep-parallel.sh SUITE N OUTDIR [evaluate options...]
#   e.g. scripts/sweep-parallel.sh cylinder_arcs 3 sweep/ --instances 4
# Writes OUTDIR/SUITE.shardKofN.jsonl (K = 0..N-1), then OUTDIR/SUITE.jsonl via castbench merge.
# CASTBENCH (default build/apps/castbench), JOBS (parallel jobs, default N) and CASTBENCH_THREADS
# (threads per shard) are read from the environment.
set -euo pipefail
if [ $# -lt 3 ]; then
  sed -n '2,9p' "$0" >&2
  exit 2
fi
SUITE=$1 N=$2 OUT=$3
shift 3
BIN=${CASTBENCH:-$(cd "$(dirname "$0")/.." && pwd)/build/apps/castbench}
command -v parallel >/dev/null || { echo "sweep-parallel: GNU parallel is not installed (apt-get install parallel)" >&2; exit 2; }
[[ $N =~ ^[1-9][0-9]*$ ]] || { echo "sweep-parallel: N must be a positive integer, found '$N'" >&2; exit 2; }
mkdir -p "$OUT"
rm -f "$OUT/$SUITE".shard*of"$N".jsonl
# --halt now,fail=1: one failing shard stops the sweep with its exit code.
# shellcheck disable=SC2086
seq 0 $((N - 1)) | parallel --will-cite --halt now,fail=1 -j "${JOBS:-$N}" ${PARALLEL_OPTS:-} \
  "$BIN" evaluate --suite "$SUITE" --shard {}/"$N" --out "$OUT" --quiet "$@"
shards=()
for k in $(seq 0 $((N - 1))); do shards+=("$OUT/$SUITE.shard${k}of$N.jsonl"); done
"$BIN" merge "$OUT/$SUITE.jsonl" "${shards[@]}"
