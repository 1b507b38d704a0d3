#!/usr/bin/env bash
# End-to-end checks of `castbench inspect` (issue 12): a generated specimen with robot error,
# the JSON contract (features, registration, plan), the Markdown report, and bad input as exit
# 2 naming the problem. Usage: cli_inspect_test.sh path/to/castbench
set -u
BIN=$1
source "$(dirname "$0")/cli_lib.sh"

# A small specimen (640 x 512 pixels, 0.3 mm spacing), 3 views, the paper robot.
"$BIN" generate --scene paper-specimen --seed 4 --out "$TMP/s" --param views=3 \
  --param view_angle=20 --param width=640 --param height=512 --param spacing=0.3 \
  --param robot_accuracy_mm=0.3 --param robot_accuracy_deg=0.03 \
  --param robot_repeatability_mm=0.06 --param robot_repeatability_deg=0.005 >/dev/null ||
  { echo "generate failed"; exit 1; }
S=$TMP/s
C=$S/calibration.json
"$BIN" inspect --scans "$S" --calibration "$C" --robot-sigma 0.31,0.031 --json >"$TMP/out.json" 2>&1
expect 0 '"holes": \[\s*\{\s*"center"' -- bash -c "tr -d '\n' <'$TMP/out.json'"
expect 0 '"cylinders": \[' -- bash -c "tr -d '\n' <'$TMP/out.json'"
expect 0 '"registration": \[\s*\{\s*"file": "scan_000.ply",\s*"T_base_camera"' -- bash -c "tr -d '\n' <'$TMP/out.json'"
expect 0 '"plan": \{\s*"method": "held_karp",\s*"order"' -- bash -c "tr -d '\n' <'$TMP/out.json'"
expect 0 '"optimal": true' -- cat "$TMP/out.json"
expect 0 '"poses": \[\s*\{\s*"feature"' -- bash -c "tr -d '\n' <'$TMP/out.json'"
expect 0 '"covariance"' -- cat "$TMP/out.json"
# Nine holes, each once.
expect 0 '^9$' -- bash -c "grep -c '\"diameter\"' '$TMP/out.json'"
# The start and the standoff: every tool point 5 mm above its hole along the axis.
expect 0 '"standoff": 5' -- "$BIN" inspect --scans "$S" --calibration "$C" --standoff 5 --start 0,0,800 --json --cylinders none
expect 0 '"start": \[\s*0\.0,\s*0\.0,\s*800\.0' -- bash -c "'$BIN' inspect --scans '$S' --calibration '$C' --start 0,0,800 --json --cylinders none | tr -d '\n'"
# The report.
expect 0 '' -- "$BIN" inspect --scans "$S" --calibration "$C" --out "$TMP/report" --cylinders none
expect 0 '## Plan' -- cat "$TMP/report/inspect.md"
expect 0 '<svg' -- cat "$TMP/report/plan.svg"
# Every registration method runs.
for m in pose_prior pcl_icp pcl_icp_normals pcl_gicp joint_ceres; do
  expect 0 "\"registration_method\": \"$m\"" -- "$BIN" inspect --scans "$S" --calibration "$C" --method $m --cylinders none --json
done
# Bad input: exit 2 naming the problem.
expect 2 'castbench: error: .*unknown registration method' -- "$BIN" inspect --scans "$S" --calibration "$C" --method nope
expect 2 'castbench: error: .*--robot-sigma' -- "$BIN" inspect --scans "$S" --calibration "$C" --robot-sigma 1
expect 2 'castbench: error: .*not a directory' -- "$BIN" inspect --scans "$TMP/none" --calibration "$C"
mkdir -p "$TMP/bad1" && cp "$S/poses.json" "$TMP/bad1/"
expect 2 'castbench: error: .*scan file .*scan_000.ply.* is missing' -- "$BIN" inspect --scans "$TMP/bad1" --calibration "$C"
mkdir -p "$TMP/bad2"
expect 2 'castbench: error: .*poses.json is missing' -- "$BIN" inspect --scans "$TMP/bad2" --calibration "$C"
mkdir -p "$TMP/bad3" && cp "$S/scan_000.ply" "$TMP/bad3/"
printf '{"scans": [{"file": "scan_000.ply", "T_base_flange": [1,0,0,0, 0,2,0,0, 0,0,1,0, 0,0,0,1]}]}' >"$TMP/bad3/poses.json"
expect 2 'castbench: error: .*scans\[0\]\.T_base_flange: not rigid' -- "$BIN" inspect --scans "$TMP/bad3" --calibration "$C"
printf '{"K": null}' >"$TMP/nocal.json"
expect 2 'castbench: error: .*T_flange_camera: missing' -- "$BIN" inspect --scans "$S" --calibration "$TMP/nocal.json"
expect 2 'castbench: error: .*cannot open' -- "$BIN" inspect --scans "$S" --calibration "$TMP/missing.json"
head -c 2000 "$S/scan_000.ply" >"$TMP/bad3/scan_000.ply"
printf '{"scans": [{"file": "scan_000.ply", "T_base_flange": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]}]}' >"$TMP/bad3/poses.json"
expect 2 'castbench: error: .*scan_000.ply' -- "$BIN" inspect --scans "$TMP/bad3" --calibration "$C"
expect 2 'castbench: error: .*robot_correlation' -- "$BIN" inspect --scans "$S" --calibration "$C" --robot-correlation 2

# The suite's report from records: two runs of one case, the holes seen whole, NEES interval
# and pooled p.
mkdir -p "$TMP/rec"
for k in 0 1; do
  printf '{"family":"inspect","method":"joint_ceres","dataset":"tilted-plate_v3_a20_exact_exact","seed":%d,"instance":%d,"termination":"feasible","seconds":9,"metrics":{"center_max":0.01,"center_mean":0.005,"distance_mean":0.005,"duplicates":0,"holes_found":8,"holes_seen":7,"holes_true":8,"limit_mean":0,"matched":8,"matched_seen":7,"missed":0,"nees":%s,"nees_n":8,"spurious":0},"labels":{}}\n' $k $k $((k + 1)) >>"$TMP/rec/inspect.jsonl"
done
expect 0 '' -- "$BIN" report inspect --records "$TMP/rec/inspect.jsonl" --out "$TMP/rec"
expect 0 '\| tilted-plate_v3_a20_exact_exact \| joint_ceres \| 2 \| 16/16 \| 14/14 \| 0 \| 0 \| 0 / 0 \| 0.0050 .* \| 1.50 \| -4.85–7.85 \|' -- cat "$TMP/rec/inspect_suite.md"
expect 2 'castbench: error: .*needs --records' -- "$BIN" report inspect --out "$TMP/rec"
# The suite's new axes are checked.
expect 2 'castbench: error: .*--samplings' -- "$BIN" evaluate --suite inspect --samplings 5 --out "$TMP/rec"
expect 2 'castbench: error: .*--view-angles' -- "$BIN" evaluate --suite inspect --view-angles 75 --out "$TMP/rec"

echo "cli_inspect: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
