#!/usr/bin/env bash
# The regression guard on hand-made runs: a uniformly slower machine passes (the reference
# benchmark divides it out), a real slowdown of one benchmark fails, bad input is exit 2.
set -u
GUARD=$1
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
run() {  # run FILE REF_NS A_NS B_NS
  cat >"$1" <<JSON
{"context": {}, "benchmarks": [
 {"name": "BM_Reference_median", "run_name": "BM_Reference", "run_type": "aggregate",
  "aggregate_name": "median", "cpu_time": $2, "time_unit": "ns"},
 {"name": "a_median", "run_name": "a", "run_type": "aggregate", "aggregate_name": "median",
  "cpu_time": $3, "time_unit": "ns"},
 {"name": "b", "run_name": "b", "run_type": "iteration", "cpu_time": $4, "time_unit": "us"}]}
JSON
}
run "$TMP/base.json" 1000 5000 7
run "$TMP/slow_machine.json" 2000 10000 14   # everything 2x: no regression
run "$TMP/regressed.json" 1000 5000 21        # b 3x slower on the same machine
fail=0
"$GUARD" --baseline "$TMP/base.json" --current "$TMP/base.json" >/dev/null || { echo "FAIL: identical runs"; fail=1; }
"$GUARD" --baseline "$TMP/base.json" --current "$TMP/slow_machine.json" >/dev/null || { echo "FAIL: slower machine flagged"; fail=1; }
"$GUARD" --baseline "$TMP/base.json" --current "$TMP/regressed.json" >"$TMP/out"; rc=$?
[ "$rc" -eq 1 ] && grep -q "REGRESSION" "$TMP/out" || { echo "FAIL: regression not caught (rc $rc)"; fail=1; }
echo "not json" >"$TMP/bad.json"
"$GUARD" --baseline "$TMP/base.json" --current "$TMP/bad.json" 2>/dev/null; rc=$?
[ "$rc" -eq 2 ] || { echo "FAIL: bad input rc $rc"; fail=1; }
"$GUARD" --threshold 0.5 --baseline "$TMP/base.json" --current "$TMP/base.json" 2>/dev/null; rc=$?
[ "$rc" -eq 2 ] || { echo "FAIL: bad threshold rc $rc"; fail=1; }
[ "$fail" -eq 0 ] && echo "guard: 5 passed, 0 failed"
exit $fail
