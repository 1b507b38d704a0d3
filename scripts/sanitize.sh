#!/usr/bin/env bash
# Builds castbench with AddressSanitizer + UndefinedBehaviorSanitizer (the `sanitize` preset,
# build-sanitize/) and runs the test suite under it (-LE slow); any sanitizer report fails the
# run. A full second build: by default one compile job, niced (CASTBENCH_JOBS=N for more).
#   scripts/sanitize.sh                 build, then ctest --preset sanitize
#   scripts/sanitize.sh -R CloudIo      extra arguments go to ctest
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=1
if [ ! -f build-sanitize/CMakeCache.txt ]; then
  cmake --preset sanitize
fi
nice -n 19 cmake --build --preset sanitize --parallel "${CASTBENCH_JOBS:-1}"
# The options of the preset, also for tests that start castbench themselves (cli_test.sh).
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
nice -n 10 ctest --preset sanitize --parallel "${CASTBENCH_TEST_JOBS:-2}" "$@"
