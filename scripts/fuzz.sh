#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/, clang, ASan + UBSan + coverage) in build-fuzz/ and runs
# them one at a time, niced, each with its committed seed corpus (fuzz/corpus/<target>/, read
# only) and a scratch working corpus (build-fuzz/corpus/<target>/).
#
#   scripts/fuzz.sh                     build, then run every target for FUZZ_SECONDS (600)
#   scripts/fuzz.sh fuzz_pcd fuzz_ply   only these targets
#   FUZZ_SECONDS=60 scripts/fuzz.sh     shorter runs
#   FUZZ_SECONDS=0 scripts/fuzz.sh      replay the seed corpora once, no mutation (CI: the
#                                       targets build and accept their corpora; deterministic)
#   FUZZ_BUILD_ONLY=1 scripts/fuzz.sh   build only
#
# libFuzzer stops at its first finding; fix it, add the input to tests/fixtures/fuzz/ (MANIFEST)
# and run the target again. A timeout is worth reproducing alone before believing it: on a
# loaded machine ASan's allocator can stall (-timeout=30 for that reason).
# A finding is written as build-fuzz/findings/<target>/crash-* (or leak-, oom-, timeout-); the
# summary line per target (runs, coverage, findings) goes to build-fuzz/fuzz-summary.txt.
# Reproduce a finding with: build-fuzz/fuzz/<target> <file>. Packages: scripts/install-fuzz-deps.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-fuzz-deps.sh
BUILD_DIR=${CASTBENCH_FUZZ_BUILD_DIR:-build-fuzz}
SECONDS_PER_TARGET=${FUZZ_SECONDS:-600}
ALL=(fuzz_tsplib fuzz_xyz fuzz_nist_ds fuzz_ply fuzz_pcd fuzz_session fuzz_inspect_poses
  fuzz_inspect_calibration)
TARGETS=("$@")
[ ${#TARGETS[@]} -eq 0 ] && TARGETS=("${ALL[@]}")

export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=1
# EIGEN_MALLOC_ALREADY_ALIGNED=1 for C++: Eigen's storage must be allocated as Debian's PCL,
# built without ASan, frees it (see scripts/sanitize.sh).
FLAGS="-fsanitize=address,undefined,fuzzer-no-link -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g"
if [ ! -f "$BUILD_DIR/CMakeCache.txt" ]; then
  CC=clang CXX=clang++ cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCASTBENCH_FUZZ=ON -DCASTBENCH_BUILD_TESTS=OFF -DCASTBENCH_BUILD_BENCHMARKS=OFF \
    -DCMAKE_C_FLAGS="$FLAGS" -DCMAKE_CXX_FLAGS="$FLAGS -DEIGEN_MALLOC_ALREADY_ALIGNED=1"
fi
nice -n 19 cmake --build "$BUILD_DIR" --parallel "${CASTBENCH_JOBS:-1}" --target "${TARGETS[@]}"
[ -n "${FUZZ_BUILD_ONLY:-}" ] && exit 0

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
status=0
for t in "${TARGETS[@]}"; do
  work="$BUILD_DIR/corpus/$t" findings="$BUILD_DIR/findings/$t" log="$BUILD_DIR/fuzz-$t.log"
  mkdir -p "$work" "$findings"
  echo "fuzz: $t for ${SECONDS_PER_TARGET}s (log $log)"
  # -rss_limit_mb: a reader that allocates from an unchecked header count is an OOM finding.
  start=$(date +%s)
  set +e
  if [ "$SECONDS_PER_TARGET" = 0 ]; then
    limit=(-runs=0)
  else
    limit=(-max_total_time="$SECONDS_PER_TARGET")
  fi
  nice -n 19 "$BUILD_DIR/fuzz/$t" "$work" "fuzz/corpus/$t" "${limit[@]}" \
    -max_len=4096 -timeout=30 -rss_limit_mb=1024 -malloc_limit_mb=512 -print_final_stats=1 \
    -artifact_prefix="$findings/" >"$log" 2>&1
  rc=$?
  set -e
  elapsed=$(($(date +%s) - start))
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || true)
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 || true)
  n=$(find "$findings" -type f | wc -l)
  line="$t: exit $rc, ${runs:-?} runs in ${elapsed}s, ${cov:-cov: ?}, $n findings"
  echo "$line" | tee -a "$BUILD_DIR/fuzz-summary.txt"
  [ "$rc" -ne 0 ] && status=1
done
exit $status
