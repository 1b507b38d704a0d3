#!/usr/bin/env bash
# The README's test command: install what is missing, build, run the test suite.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
BUILD_DIR=${CASTBENCH_BUILD_DIR:-build}
ctest --test-dir "$BUILD_DIR" --output-on-failure --parallel "$(nproc)" -LE slow "$@"
