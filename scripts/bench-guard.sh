#!/usr/bin/env bash
# Runs the speed suite and compares it with the committed baseline (benchmarks/README.md).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${CASTBENCH_BUILD_DIR:-build}
OUT=${1:-$BUILD_DIR/bench-current.json}
"$BUILD_DIR/benchmarks/castbench_speed" --benchmark_repetitions=3 \
  --benchmark_report_aggregates_only=true --benchmark_out="$OUT" --benchmark_out_format=json
"$BUILD_DIR/benchmarks/castbench_guard" --baseline benchmarks/baseline/speed.json \
  --current "$OUT" --threshold "${CASTBENCH_GUARD_THRESHOLD:-2.0}"
