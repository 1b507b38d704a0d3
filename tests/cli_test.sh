#!/usr/bin/env bash
# End-to-end checks of the castbench command line: the contract's exit codes, error messages
# on stderr, and JSON on stdout. Usage: cli_test.sh path/to/castbench path/to/shared/data
set -u
BIN=$1
DATA=$2
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
pass=0
fail=0

# expect CODE PATTERN -- command...   (PATTERN is grepped in stdout+stderr)
expect() {
  local code=$1 pattern=$2
  shift 3
  local out rc
  out=$("$@" 2>&1)
  rc=$?
  if [ "$rc" -eq "$code" ] && grep -qE -- "$pattern" <<<"$out"; then
    pass=$((pass + 1))
  else
    fail=$((fail + 1))
    echo "FAIL: $* -> exit $rc (want $code), output:"
    echo "$out" | head -5
    echo "  (wanted /$pattern/)"
  fi
}

printf '250 200 0\n600 150 0\n300 450 0\n' >"$TMP/abc.xyz"
printf '1 2 3\n' >"$TMP/one.xyz"
printf '1 2 3\n4 5 6\n1 2 3\n' >"$TMP/dup.xyz"
printf '1 2 3\n4 nan 6\n' >"$TMP/nan.xyz"
: >"$TMP/empty.xyz"
printf 'NAME: t\nTYPE: TSP\nDIMENSION: 5\nEDGE_WEIGHT_TYPE: EUC_2D\nNODE_COORD_SECTION\n1 0 0\n2 1 1\n' >"$TMP/trunc.tsp"

expect 0 '"tour"' -- "$BIN" list --json
expect 0 'held_karp' -- "$BIN" list
expect 0 'Usage' -- "$BIN" plan --help
expect 0 'Usage' -- "$BIN" list --help
expect 0 'Usage' -- "$BIN" evaluate --help
expect 0 'Usage' -- "$BIN" report --help
# The paper's example: shortest open path from O over A, B, C is A -> C -> B, 999.37 mm.
expect 0 '"length": 999.37' -- "$BIN" plan --input "$TMP/abc.xyz" --start 0,0,0 --json
expect 0 '"order": \[\s*0,\s*2,\s*1\s*\]' -- bash -c "'$BIN' plan --input '$TMP/abc.xyz' --start 0,0,0 --json | tr -d '\n'"
expect 0 '"optimal": true' -- "$BIN" plan --input "$TMP/abc.xyz" --start 0,0,0 --method enumerate --json
expect 0 '"method": "held_karp"' -- "$BIN" plan --input "$TMP/abc.xyz" --start 0,0,0 --json
expect 0 '"length": 3323' -- "$BIN" plan --input "$DATA/tsplib/burma14.tsp" --closed --json
expect 0 '"closed": true' -- "$BIN" plan --input "$DATA/tsplib/burma14.tsp" --closed --method local_search --time-limit 0.2 --json
expect 0 'length' -- "$BIN" plan --input "$TMP/abc.xyz" --start-node 1
# Bad input: exit 2 and a message naming the problem.
expect 2 'castbench: error: .*no points' -- "$BIN" plan --input "$TMP/empty.xyz"
expect 2 'castbench: error: .*at least 2 nodes' -- "$BIN" plan --input "$TMP/one.xyz"
expect 2 'castbench: error: .*identical' -- "$BIN" plan --input "$TMP/dup.xyz"
expect 2 'castbench: error: .*not finite' -- "$BIN" plan --input "$TMP/nan.xyz"
expect 2 'castbench: error: .*ends after 2 of 5' -- "$BIN" plan --input "$TMP/trunc.tsp"
expect 2 'castbench: error: .*cannot open' -- "$BIN" plan --input "$TMP/missing.xyz"
expect 2 'castbench: error: .*unknown tour method .*known: auto' -- "$BIN" plan --input "$TMP/abc.xyz" --method nope
expect 2 'castbench: error: .*--start expects' -- "$BIN" plan --input "$TMP/abc.xyz" --start 1,2,x
expect 2 'castbench: error: .*not both' -- "$BIN" plan --input "$TMP/abc.xyz" --start 0,0,0 --start-node 1
expect 2 'castbench: error: .*outside' -- "$BIN" plan --input "$TMP/abc.xyz" --start-node 9
expect 2 'castbench: error: .*refus' -- "$BIN" plan --input "$DATA/tsplib/gr17.tsp" --method enumerate --max-enumerate 5
expect 2 'castbench: error' -- "$BIN" plan --input "$TMP/abc.xyz" --bogus
expect 2 'castbench: error' -- "$BIN" frobnicate
expect 2 'castbench: error' -- "$BIN"
expect 2 'castbench: error: .*unknown suite' -- "$BIN" evaluate --suite nope --out "$TMP/o"
expect 2 'castbench: error: .*unknown report' -- "$BIN" report nope --out "$TMP/o"
# Evaluate + report: records, then a table.
expect 0 'wrote' -- "$BIN" evaluate --suite tour_comparison --sizes 4,6 --instances 1 --time-limit 0.05 --out "$TMP/e" --quiet
expect 0 'wrote' -- "$BIN" report tour --records "$TMP/e/tour_comparison.jsonl" --out "$TMP/e"
expect 0 'held_karp' -- cat "$TMP/e/tour_comparison.md"
expect 0 'wrote' -- "$BIN" report paper --out "$TMP/p"
expect 0 'Table 3' -- cat "$TMP/p/paper.md"
expect 0 'Table 2' -- cat "$TMP/p/paper.md"
expect 0 'wrote' -- "$BIN" evaluate --suite cylinder_arcs --arcs 60 --sigmas 0.03 --outliers 0.02 --instances 1 --points 500 --methods robust_least_squares,ceres_lm --out "$TMP/c" --quiet
expect 0 'wrote' -- "$BIN" report cylinder --records "$TMP/c/cylinder_arcs.jsonl" --out "$TMP/c"
expect 0 'robust_least_squares' -- cat "$TMP/c/cylinder_arcs.md"
# fit-cylinder: NIST cyl1 (diameter 57.2892295 in cyl1.fit), degenerate and bad input.
printf '0 0 0\n1 0 0\n0 1 0\n1 1 0\n2 0 0\n0 2 0\n2 2 0\n' >"$TMP/plane.xyz"
expect 0 '"radius": 28.644614' -- "$BIN" fit-cylinder --input "$DATA/nist/cylinder/cyl1.ds" --json
expect 0 '"termination": "converged"' -- "$BIN" fit-cylinder --input "$DATA/nist/cylinder/cyl1.ds" --method ceres_lm --json
expect 0 '"seconds"' -- "$BIN" fit-cylinder --input "$DATA/nist/cylinder/cyl1.ds" --method nlopt_minimum_zone --json
expect 0 'radius:' -- "$BIN" fit-cylinder --input "$DATA/nist/cylinder/cyl1.ds"
expect 2 '"termination": "degenerate"' -- "$BIN" fit-cylinder --input "$TMP/plane.xyz" --json
expect 2 'castbench: error: .*coplanar' -- "$BIN" fit-cylinder --input "$TMP/plane.xyz"
expect 2 'castbench: error: .*not finite' -- "$BIN" fit-cylinder --input "$TMP/nan.xyz"
expect 2 'castbench: error: .*unknown cylinder method' -- "$BIN" fit-cylinder --input "$TMP/abc.xyz" --method nope
expect 0 'robust_least_squares' -- "$BIN" list
expect 0 '"cylinder"' -- "$BIN" list --json
# Determinism: the same seed gives the same bytes.
"$BIN" plan --input "$DATA/tsplib/kroA100.tsp" --closed --method local_search --time-limit 0 --seed 4 --json | grep -v seconds >"$TMP/r1"
"$BIN" plan --input "$DATA/tsplib/kroA100.tsp" --closed --method local_search --time-limit 0 --seed 4 --json | grep -v seconds >"$TMP/r2"
expect 0 '' -- cmp "$TMP/r1" "$TMP/r2"

echo "cli: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
