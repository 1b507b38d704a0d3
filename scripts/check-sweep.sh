#!/usr/bin/env bash
# CI: a suite run unsharded and as N = 3 shards through scripts/sweep-parallel.sh (GNU parallel)
# must give the same records once merged, timings aside, in the same order, nothing twice.
#   scripts/check-sweep.sh [SUITE] [evaluate options...]   (default: a small cylinder_arcs)
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${CASTBENCH:-build/apps/castbench}
SUITE=${1:-cylinder_arcs}
shift || true
ARGS=("$@")
[ ${#ARGS[@]} -eq 0 ] && ARGS=(--arcs 60,180 --sigmas 0.03 --outliers 0,0.05 --instances 2 --points 400
  --methods robust_least_squares,ceres_lm,pcl_ransac)
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
"$BIN" evaluate --suite "$SUITE" --out "$TMP/whole" --quiet "${ARGS[@]}"
CASTBENCH=$BIN bash scripts/sweep-parallel.sh "$SUITE" 3 "$TMP/sweep" "${ARGS[@]}"
strip() { sed -E 's/"(seconds|seconds_[a-z_]+)": *[-+0-9.eE]+,?//g' "$1"; }
whole=$(strip "$TMP/whole/$SUITE.jsonl")
merged=$(strip "$TMP/sweep/$SUITE.jsonl")
n=$(wc -l <"$TMP/whole/$SUITE.jsonl")
if [ "$whole" != "$merged" ]; then
  echo "check-sweep: merged shards differ from the unsharded run:" >&2
  diff <(echo "$whole") <(echo "$merged") | head -10 >&2
  exit 1
fi
dups=$(echo "$merged" | sort | uniq -d | wc -l)
if [ "$dups" -ne 0 ] || [ "$n" -lt 2 ]; then
  echo "check-sweep: $dups records twice, $n records" >&2
  exit 1
fi
echo "check-sweep: $SUITE: $n records from 3 shards equal the unsharded run (timings aside)"
