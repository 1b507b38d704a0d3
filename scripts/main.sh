#!/usr/bin/env bash
# The README's main job: install what is missing, build, then regenerate the paper's tables
# and the method comparison on the built-in default data, writing into reports/out/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
BUILD_DIR=${CASTBENCH_BUILD_DIR:-build}
OUT=${1:-reports/out}
mkdir -p "$OUT"
"$BUILD_DIR/apps/castbench" report paper --out "$OUT"
"$BUILD_DIR/apps/castbench" evaluate --suite tour_comparison --out "$OUT"
"$BUILD_DIR/apps/castbench" report tour --records "$OUT/tour_comparison.jsonl" --out "$OUT"
echo "castbench: wrote $OUT/paper.md and $OUT/tour_comparison.md"
