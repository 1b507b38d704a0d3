#!/usr/bin/env bash
# The README's main job: install what is missing, build, then regenerate the paper's tables
# and the method comparison on the built-in default data, writing into reports/out/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
BUILD_DIR=${CASTBENCH_BUILD_DIR:-build}
BIN="$BUILD_DIR/apps/castbench"
OUT=${1:-reports/out}
mkdir -p "$OUT"
# Table 1's error budget: 24 Monte Carlo runs per row here (about 25 s each on 2 cores); the
# issue's 200 by `report paper --budget-runs 200` (about 90 minutes).
"$BIN" report paper --out "$OUT" --budget-runs 24
"$BIN" evaluate --suite tour_comparison --out "$OUT" --quiet
"$BIN" evaluate --suite tsplib --out "$OUT" --quiet
"$BIN" report tour --records "$OUT/tour_comparison.jsonl" "$OUT/tsplib.jsonl" --out "$OUT"
"$BIN" evaluate --suite cylinder_arcs --out "$OUT" --quiet
"$BIN" report cylinder --records "$OUT/cylinder_arcs.jsonl" --out "$OUT"
"$BIN" evaluate --suite holes --out "$OUT" --quiet
"$BIN" report holes --records "$OUT/holes.jsonl" --out "$OUT"
"$BIN" evaluate --suite holes_anywhere --out "$OUT" --quiet
"$BIN" evaluate --suite registration --out "$OUT" --quiet
"$BIN" evaluate --suite inspect --out "$OUT" --quiet
"$BIN" report inspect --records "$OUT/inspect.jsonl" --out "$OUT"
echo "castbench: wrote $OUT/paper.md (figures: $OUT/paper.html), $OUT/tour_comparison.md, $OUT/cylinder_arcs.md, $OUT/holes.md, $OUT/inspect_suite.md and the records ($OUT/*.jsonl)"
