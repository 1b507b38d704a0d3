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
# Configured every time, so a flag changed in the preset reaches an existing build-sanitize/.
# The preset defines EIGEN_MALLOC_ALREADY_ALIGNED=1: Eigen turns its glibc-malloc-is-aligned
# assumption off when __SANITIZE_ADDRESS__ is defined and then allocates with an offset of its
# own (handmade_aligned_malloc), while Debian's Ceres and PCL, built without ASan, release the
# same Eigen storage with plain free(); ASan reported that mismatch as "attempting free on
# address which was not malloc()-ed" in Ceres' covariance. glibc's and ASan's malloc both
# return 16-byte aligned blocks on x86_64 (Eigen's aligned_malloc asserts it where assertions are on).
cmake --preset sanitize >/dev/null
nice -n 19 cmake --build --preset sanitize --parallel "${CASTBENCH_JOBS:-1}"
# The options of the preset, also for tests that start castbench themselves (cli_test.sh).
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
nice -n 10 ctest --preset sanitize --parallel "${CASTBENCH_TEST_JOBS:-2}" "$@"
