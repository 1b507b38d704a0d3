#!/usr/bin/env bash
# The full-size paper-specimen scan: deterministic bytes whatever the thread count, another
# seed other bytes, and a part-point count within 3 % of the paper's 920,688.
# Usage: generate_full_test.sh path/to/castbench
set -eu
BIN=$1
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
"$BIN" generate --scene paper-specimen --seed 5 --out "$TMP/a" --threads 1 --json >"$TMP/a.json"
"$BIN" generate --scene paper-specimen --seed 5 --out "$TMP/b" --threads 2 >/dev/null
"$BIN" generate --scene paper-specimen --seed 6 --out "$TMP/c" >/dev/null
cmp "$TMP/a/scan_000.ply" "$TMP/b/scan_000.ply"
cmp "$TMP/a/spliced.ply" "$TMP/b/spliced.ply"
cmp "$TMP/a/truth.json" "$TMP/b/truth.json"
if cmp -s "$TMP/a/scan_000.ply" "$TMP/c/scan_000.ply"; then
  echo "seeds 5 and 6 gave the same scan"
  exit 1
fi
n=$(tr -d ' \n' <"$TMP/a.json" | grep -o '"part_points":[0-9]*' | head -1 | cut -d: -f2)
echo "part points: $n (paper: 920688)"
[ "$n" -gt 893067 ] && [ "$n" -lt 948309 ]
