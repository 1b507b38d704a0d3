#!/usr/bin/env bash
# Determinism across thread counts: every verb that writes output gives the same bytes with
# CASTBENCH_THREADS=1 and CASTBENCH_THREADS=2 (and the verbs' own --threads 1 / 2) for the same
# seed; only the wall-clock fields ("seconds", "read_seconds", ...) may differ and are removed
# before comparing. Usage: determinism_test.sh path/to/castbench path/to/shared/data
set -u
BIN=$(realpath "$1")
DATA=$2
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
pass=0
fail=0
SMALL="--param width=160 --param height=128 --param spacing=1.2"

# Wall-clock fields out, whether on their own line (pretty JSON) or inside a record line.
# Wall-clock fields: "seconds", "read_seconds", metrics "seconds_filter"..., and objects such
# as "stage_seconds": {...} in pretty-printed JSON.
strip_times() {
  awk '/"[a-z_]*seconds": *\{/ { skip = 1; next } skip && /^ *\},?$/ { skip = 0; next } !skip' |
    sed -E 's/"([a-z_]*seconds|seconds_[a-z_]+)": *[-+0-9.eE]+,? *//g; s/, *\}/}/g'
}

# run T NAME -- command...: stdout (timings stripped) to $TMP/T/NAME.out, and any files the
# command writes under $TMP/T/NAME/.
run() {
  local t=$1 name=$2
  shift 3
  mkdir -p "$TMP/$t/$name"
  (set -o pipefail && cd "$TMP/$t/$name" &&
    CASTBENCH_THREADS=$t "$@" 2>"$TMP/$t/$name.err" | strip_times >"$TMP/$t/$name.out")
  local rc=$?
  echo "$rc" >"$TMP/$t/$name.rc"
}

for t in 1 2; do
  run $t generate -- "$BIN" generate --scene paper-specimen --seed 11 --out out $SMALL --json
  run $t generate_views -- "$BIN" generate --scene paper-specimen --seed 12 --out out --param width=320 --param height=256 --param spacing=0.6 --param views=2 --param view_angle=15 --param robot_accuracy_mm=0.3 --param robot_accuracy_deg=0.03 --json
  run $t generate_threads -- "$BIN" generate --scene casting --seed 5 --out out $SMALL --param views=2 --threads $t --json
  run $t detect_holes -- "$BIN" detect-holes --input "$TMP/1/generate/out/spliced.ply" --json
  run $t detect_holes_threads -- "$BIN" detect-holes --input "$TMP/1/generate/out/spliced.ply" --threads $t --json
  run $t detect_holes_alpha -- "$BIN" detect-holes --input "$TMP/1/generate/out/spliced.ply" --method cgal_alpha_shape --json
  run $t inspect -- "$BIN" inspect --scans "$TMP/1/generate_views/out" --calibration "$TMP/1/generate_views/out/calibration.json" --json
  run $t plan -- "$BIN" plan --input "$DATA/tsplib/burma14.tsp" --closed --json
  run $t plan_points -- "$BIN" plan --input "$TMP/1/generate/out/spliced.ply" --start 0,0,0 --method nearest_neighbor --json
  run $t fit_plane -- "$BIN" fit-plane --input "$DATA/nist/plane/pla1.ds" --json
  run $t fit_circle -- "$BIN" fit-circle --input "$DATA/nist/cylinder/cyl1.ds" --method ransac --seed 3 --json
  run $t fit_cylinder -- "$BIN" fit-cylinder --input "$DATA/nist/cylinder/cyl1.ds" --json
  run $t evaluate_cylinder -- "$BIN" evaluate --suite cylinder_arcs --arcs 90 --sigmas 0.03 --outliers 0.02 --instances 1 --points 400 --out out --quiet
  run $t evaluate_holes -- "$BIN" evaluate --suite holes --no-specimen --spacings 0.5 --out out --quiet
done

for f in "$TMP"/1/*.rc; do
  name=$(basename "$f" .rc)
  ok=1
  [ "$(cat "$f")" = "$(cat "$TMP/2/$name.rc")" ] || ok=0
  cmp -s "$TMP/1/$name.out" "$TMP/2/$name.out" || ok=0
  # Files the verb wrote: compared byte for byte, record files with timings stripped.
  for g in $(cd "$TMP/1/$name" && find . -type f | sort); do
    if [[ $g == *.jsonl ]]; then
      cmp -s <(strip_times <"$TMP/1/$name/$g") <(strip_times <"$TMP/2/$name/$g") || ok=0
    else
      cmp -s "$TMP/1/$name/$g" "$TMP/2/$name/$g" || ok=0
    fi
  done
  [ "$(cd "$TMP/1/$name" && find . -type f | sort)" = "$(cd "$TMP/2/$name" && find . -type f | sort)" ] || ok=0
  if [ "$(cat "$f")" != 0 ]; then
    ok=0
    echo "FAIL: $name exited $(cat "$f"):"
    head -3 "$TMP/1/$name.err"
  fi
  if [ $ok = 1 ]; then
    pass=$((pass + 1))
  else
    fail=$((fail + 1))
    echo "FAIL: $name differs between 1 and 2 threads"
    diff <(head -c 2000 "$TMP/1/$name.out") <(head -c 2000 "$TMP/2/$name.out") | head -10
  fi
done
# A bad value is an error, not a silent default.
CASTBENCH_THREADS=two "$BIN" detect-holes --input "$TMP/1/generate/out/spliced.ply" >/dev/null 2>"$TMP/bad.err"
rc=$?
if [ $rc -eq 2 ] && grep -q "CASTBENCH_THREADS" "$TMP/bad.err"; then pass=$((pass + 1)); else
  fail=$((fail + 1))
  echo "FAIL: CASTBENCH_THREADS=two -> exit $rc"
fi
echo "determinism: $pass passed, $fail failed"
[ $fail -eq 0 ]
