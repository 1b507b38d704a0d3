#!/usr/bin/env bash
# End-to-end checks of the castbench command line: the contract's exit codes, error messages
# on stderr, and JSON on stdout. Usage: cli_test.sh path/to/castbench path/to/shared/data
set -u
BIN=$1
DATA=$2
source "$(dirname "$0")/cli_lib.sh"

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
expect 2 'castbench: error: .*--targets' -- "$BIN" evaluate --suite calibration --targets checkers --out "$TMP/o"
expect 2 'castbench: error: --instances: Value 0 not in range 1 to' -- "$BIN" evaluate --suite tsplib --instances 0 --out "$TMP/o"
expect 2 'castbench: error: --start-node: Value -1 not in range 0 to' -- "$BIN" plan --input "$TMP/abc.xyz" --start-node -1
# Evaluate + report: records, then a table.
expect 0 'wrote' -- "$BIN" evaluate --suite tour_comparison --sizes 4,6 --instances 1 --time-limit 0.05 --out "$TMP/e" --quiet
expect 0 'wrote' -- "$BIN" report tour --records "$TMP/e/tour_comparison.jsonl" --out "$TMP/e"
expect 0 'held_karp' -- cat "$TMP/e/tour_comparison.md"
expect 0 'wrote' -- "$BIN" report paper --out "$TMP/p" --no-simulation
expect 0 'Table 3' -- cat "$TMP/p/paper.md"
expect 0 'Table 1 .*Skipped' -- bash -c "tr -d '\n' <'$TMP/p/paper.md'"
# Its figures: written, linked from the text, shown by paper.html.
for f in figure16_specimen figure17_deviations figure8_cylinder_scans table2_angle table3_paths; do
  expect 0 '</svg>' -- cat "$TMP/p/$f.svg"
  expect 0 "\]\($f.svg\)" -- cat "$TMP/p/paper.md"
  expect 0 "src=\"$f.svg\"" -- cat "$TMP/p/paper.html"
done
expect 2 'castbench: error: .*--budget-runs' -- "$BIN" report paper --out "$TMP/p" --budget-runs 0
# fit-circle / fit-plane: the Gander-Golub-Strebel example, 3D circles, NIST planes.
printf '1 7\n2 6\n5 8\n7 7\n9 5\n3 7\n' >"$TMP/ggs.xyz"
printf '1,0,5\n0,1,5\n-1,0,5\n0,-1,5\n0.6,0.8,5\n' >"$TMP/ring.csv"
printf '0 0\n1 1\n2 2\n3 3\n' >"$TMP/line.xyz"
printf '0 0 0\n1 1 1\n2 2 2\n3 3 3\n' >"$TMP/line3.xyz"
printf '0 0\n1 0\n0 nan\n' >"$TMP/nan2.xyz"
printf '2 2 2\n2 2 2\n2 2 2\n' >"$TMP/same.xyz"
expect 0 '"circle"' -- "$BIN" list --json
expect 0 '"least_squares"' -- "$BIN" list --json
expect 0 'hyper' -- "$BIN" list
expect 0 'Usage' -- "$BIN" fit-circle --help
expect 0 'Usage' -- "$BIN" fit-plane --help
expect 0 '"center": \[\s*4.7397[0-9]*,\s*2.9835[0-9]*\s*\]' -- bash -c "'$BIN' fit-circle --input '$TMP/ggs.xyz' --json | tr -d '\n'"
expect 0 '"radius": 4.7142' -- "$BIN" fit-circle --input "$TMP/ggs.xyz" --json
expect 0 '"termination": "converged"' -- "$BIN" fit-circle --input "$TMP/ggs.xyz" --json
expect 0 '"seconds"' -- "$BIN" fit-circle --input "$TMP/ggs.xyz" --method kasa --json
expect 0 '"rms"' -- "$BIN" fit-circle --input "$TMP/ggs.xyz" --method ransac --threshold 1 --seed 3 --json
expect 0 '"normal": \[\s*0.0,\s*0.0,\s*1.0\s*\]' -- bash -c "'$BIN' fit-circle --input '$TMP/ring.csv' --json | tr -d '\n'"
expect 0 '"radius": (1.0|0.99999999|1.00000000)' -- "$BIN" fit-circle --input "$TMP/ring.csv" --method taubin --json
expect 0 'radius' -- "$BIN" fit-circle --input "$TMP/ring.csv" --method pratt
expect 0 '"normal": \[\s*0.737659199497[0-9]*,\s*0.0153064189[0-9]*,\s*-0.674999717731[0-9]*' -- bash -c "'$BIN' fit-plane --input '$DATA/nist/plane/pla1.ds' --json | tr -d '\n'"
expect 0 '"point"' -- "$BIN" fit-plane --input "$DATA/nist/plane/pla1.ds" --method ransac --threshold 0.2 --json
expect 0 '"termination": "optimal"' -- "$BIN" fit-plane --input "$TMP/ring.csv" --json
expect 0 'normal' -- "$BIN" fit-plane --input "$TMP/ring.csv"
expect 2 'castbench: error: .*collinear' -- "$BIN" fit-circle --input "$TMP/line.xyz"
expect 2 'castbench: error: .*collinear' -- "$BIN" fit-circle --input "$TMP/line3.xyz" --json
expect 2 'castbench: error: .*collinear' -- "$BIN" fit-plane --input "$TMP/line3.xyz" --json
expect 2 'castbench: error: .*identical' -- "$BIN" fit-circle --input "$TMP/same.xyz" --method hyper
expect 2 'castbench: error: .*at least 3 points' -- "$BIN" fit-circle --input "$TMP/one.xyz"
expect 2 'castbench: error: .*at least 3 points' -- "$BIN" fit-plane --input "$TMP/one.xyz"
expect 2 'castbench: error: .*not finite' -- "$BIN" fit-circle --input "$TMP/nan2.xyz"
expect 2 'castbench: error: .*no points' -- "$BIN" fit-plane --input "$TMP/empty.xyz"
expect 2 'castbench: error: .*cannot open' -- "$BIN" fit-circle --input "$TMP/missing.xyz"
expect 2 'castbench: error: .*unknown circle method .*known: geometric' -- "$BIN" fit-circle --input "$TMP/ggs.xyz" --method nope
expect 2 'castbench: error: .*unknown plane method .*known: least_squares' -- "$BIN" fit-plane --input "$TMP/ring.csv" --method nope
expect 2 'castbench: error: .*ransac_threshold' -- "$BIN" fit-circle --input "$TMP/ggs.xyz" --threshold -1
expect 2 'castbench: error' -- "$BIN" fit-circle
"$BIN" fit-circle --input "$TMP/ggs.xyz" --method ransac --threshold 1 --seed 5 --json | grep -v seconds >"$TMP/c1"
"$BIN" fit-circle --input "$TMP/ggs.xyz" --method ransac --threshold 1 --seed 5 --json | grep -v seconds >"$TMP/c2"
expect 0 '' -- cmp "$TMP/c1" "$TMP/c2"
expect 0 'Table 2' -- cat "$TMP/p/paper.md"
expect 0 'wrote' -- "$BIN" evaluate --suite cylinder_arcs --arcs 60 --sigmas 0.03 --outliers 0.02 --instances 1 --points 500 --methods robust_least_squares,ceres_lm --out "$TMP/c" --quiet
expect 0 'wrote' -- "$BIN" report cylinder --records "$TMP/c/cylinder_arcs.jsonl" --out "$TMP/c"
expect 0 'robust_least_squares' -- cat "$TMP/c/cylinder_arcs.md"
expect 0 '</svg>' -- cat "$TMP/c/cylinder_angle_vs_noise.svg"
expect 2 'castbench: error: .*report holes needs --records' -- "$BIN" report holes --out "$TMP/c"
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

# generate: scenes, parameters, files; the same seed gives the same bytes, another seed others.
SMALL="--param width=160 --param height=128 --param spacing=1.2"
expect 0 'paper-specimen' -- "$BIN" list
expect 0 '"scenes"' -- "$BIN" list --json
expect 0 'Usage' -- "$BIN" generate --help
expect 0 '"holes": 9' -- "$BIN" generate --scene paper-specimen --seed 3 --out "$TMP/g1" $SMALL --json
expect 0 '' -- test -s "$TMP/g1/scan_000.ply" -a -s "$TMP/g1/spliced.ply" -a -s "$TMP/g1/truth.json"
expect 0 '"diameter": 8' -- cat "$TMP/g1/truth.json"
"$BIN" generate --scene paper-specimen --seed 3 --out "$TMP/g2" $SMALL --threads 1 >/dev/null
"$BIN" generate --scene paper-specimen --seed 4 --out "$TMP/g3" $SMALL >/dev/null
expect 0 '' -- cmp "$TMP/g1/scan_000.ply" "$TMP/g2/scan_000.ply"
expect 0 '' -- cmp "$TMP/g1/truth.json" "$TMP/g2/truth.json"
expect 1 'differ' -- cmp "$TMP/g1/scan_000.ply" "$TMP/g3/scan_000.ply"
expect 0 'scan_004.ply' -- "$BIN" generate --scene paper-cylinders --seed 1 --out "$TMP/g4" $SMALL
expect 0 'scan_000.pcd' -- "$BIN" generate --scene casting --seed 1 --out "$TMP/g5" $SMALL --param views=1 --format pcd
expect 0 'scan_000.ply' -- "$BIN" generate --scene casting --seed 1 --out "$TMP/g6" $SMALL --param views=1 --format ply-ascii
expect 0 '"holes": 8' -- "$BIN" generate --scene tilted-plate --seed 2 --out "$TMP/g8" $SMALL --param sampling=1 --json
expect 0 '"kind": "blind"' -- cat "$TMP/g8/truth.json"
expect 0 '"sampling": "jittered"' -- cat "$TMP/g8/truth.json"
expect 0 '"holes": 6' -- "$BIN" generate --scene curved-holes --seed 2 --out "$TMP/g9" $SMALL --param sampling=2 --json
expect 0 '"type": "cylinder"' -- cat "$TMP/g9/truth.json"
expect 0 '"holes": 8' -- "$BIN" generate --scene tilted-plate --seed 2 --out "$TMP/g10" $SMALL --param hole_tilt=20 --json
expect 0 '"hole_tilt": 20' -- cat "$TMP/g10/truth.json"
expect 2 'castbench: error: .*hole_tilt=50 is outside' -- "$BIN" generate --scene tilted-plate --seed 1 --out "$TMP/g7" --param hole_tilt=50
expect 2 'castbench: error: .*blind_depth=9 mm at hole_tilt=30' -- "$BIN" generate --scene tilted-plate --seed 1 --out "$TMP/g7" --param hole_tilt=30 --param blind_depth=9 --param blind_fraction=1
expect 2 'castbench: error: --hole-tilts must be in \[0, 40\]' -- "$BIN" evaluate --suite holes_anywhere --hole-tilts 50 --out "$TMP/o"
expect 2 'castbench: error: --samplings must be 0 \(lattice\)' -- "$BIN" evaluate --suite segmentation --samplings 3 --out "$TMP/o"
expect 2 'castbench: error: .*sampling=3 is outside' -- "$BIN" generate --scene tilted-plate --seed 1 --out "$TMP/g7" --param sampling=3
expect 2 'castbench: error: .*exceeds max_diameter' -- "$BIN" generate --scene tilted-plate --seed 1 --out "$TMP/g7" --param min_diameter=10 --param max_diameter=5
expect 2 'castbench: error: .*exceed the radius' -- "$BIN" generate --scene curved-holes --seed 1 --out "$TMP/g7" --param radius=10
expect 2 'castbench: error: .*unknown scene .nope.*known: paper-specimen' -- "$BIN" generate --scene nope --seed 1 --out "$TMP/g7"
expect 2 'castbench: error: .*unknown parameter .colour.' -- "$BIN" generate --scene casting --seed 1 --out "$TMP/g7" --param colour=3
expect 2 'castbench: error: .*noise expects a number' -- "$BIN" generate --scene casting --seed 1 --out "$TMP/g7" --param noise=abc
expect 2 'castbench: error: .*outside' -- "$BIN" generate --scene casting --seed 1 --out "$TMP/g7" --param spacing=-1
expect 2 'castbench: error: .*key=value' -- "$BIN" generate --scene casting --seed 1 --out "$TMP/g7" --param spacing
expect 2 'castbench: error: .*do not fit' -- "$BIN" generate --scene paper-specimen --seed 1 --out "$TMP/g7" --param holes=49 --param hole_diameter=30
expect 2 'castbench: error' -- "$BIN" generate --scene casting --seed -1 --out "$TMP/g7"
expect 2 'castbench: error' -- "$BIN" generate --scene casting --out "$TMP/g7"

# detect-holes: a small generated specimen with one 8 mm hole (PLY), a plane without holes
# (XYZ), and bad input.
"$BIN" generate --scene paper-specimen --seed 1 --out "$TMP/dh" --param width=300 --param height=240 --param holes=1 >/dev/null
expect 0 '"holes": \[\s*\{\s*"center": \[\s*-193\.04[6-8][0-9]*,\s*-1340\.94[5-7]' -- bash -c "'$BIN' detect-holes --input '$TMP/dh/spliced.ply' --json | tr -d '\n'"
expect 0 '"diameter": (7\.9[89]|8\.0[0-2])' -- "$BIN" detect-holes --input "$TMP/dh/spliced.ply" --json
expect 0 '"boundary_points": [1-9]' -- "$BIN" detect-holes --input "$TMP/dh/spliced.ply" --json --method cgal_alpha_shape
expect 0 'holes: 1 ' -- "$BIN" detect-holes --input "$TMP/dh/spliced.ply" --method pcl_angle --filter pcl_radius
awk 'BEGIN{for(i=0;i<150;i++)for(j=0;j<150;j++)printf "%.3f %.3f 0\n",i*0.1,j*0.1}' >"$TMP/plane.xyz"
expect 0 '"reason": "no hole' -- "$BIN" detect-holes --input "$TMP/plane.xyz" --json
# The same plane in metres: refused with the reason, not run for minutes.
awk 'BEGIN{for(i=0;i<150;i++)for(j=0;j<150;j++)printf "%.6f %.6f 0\n",i*0.0001,j*0.0001}' >"$TMP/plane_m.xyz"
expect 2 'castbench: error: .*refused: .*metres' -- "$BIN" detect-holes --input "$TMP/plane_m.xyz"
expect 2 'castbench: error: .*no points' -- "$BIN" detect-holes --input "$TMP/empty.xyz"
printf '0 0 0\n1 1 1\n2 2 2\n3 3 3\n4 4 4\n' >"$TMP/line5.xyz"
expect 2 'castbench: error: .*degenerate' -- "$BIN" detect-holes --input "$TMP/line5.xyz" --json
printf 'nan nan nan\n' >"$TMP/nan.xyz"
expect 2 'castbench: error: .*not finite' -- "$BIN" detect-holes --input "$TMP/nan.xyz"
# Bad files (issue 13): a directory named like a cloud, a PCD whose compressed size lies.
mkdir -p "$TMP/dir.ply"
expect 2 'castbench: error: .*dir.ply: is a directory' -- "$BIN" detect-holes --input "$TMP/dir.ply"
printf 'VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 60\nHEIGHT 1\nDATA binary_compressed\n\020\0\0\0\0\0\0\360AAAAAAAAAAAAAAAA' >"$TMP/lz.pcd"
expect 2 'castbench: error: .*lz.pcd: compressed data unpacks to 4026531840 bytes' -- "$BIN" detect-holes --input "$TMP/lz.pcd"
printf 'VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 4294967296\nHEIGHT 1\nDATA ascii\n1 2 3\n' >"$TMP/w.pcd"
expect 2 "castbench: error: .*w.pcd:5: bad WIDTH value" -- "$BIN" detect-holes --input "$TMP/w.pcd"
expect 2 'castbench: error: .*unknown boundary method' -- "$BIN" detect-holes --input "$TMP/plane.xyz" --method nope
expect 2 'castbench: error: .*unknown filter method' -- "$BIN" detect-holes --input "$TMP/plane.xyz" --filter nope
expect 2 'castbench: error: .*--rim-bias: unknown mode' -- "$BIN" detect-holes --input "$TMP/plane.xyz" --rim-bias nope
expect 0 '"rim_bias": \{[^}]*"mode": "calibrated"' -- bash -c "'$BIN' detect-holes --input '$TMP/dh/spliced.ply' --rim-bias calibrated --json | tr -d '\n'"
expect 2 'castbench: error' -- "$BIN" detect-holes --input "$TMP/missing.ply"

# calibrate camera / tcp, generate --scene calibration-session.
expect 0 '"K": \[\s*\[\s*832\.(49|50)' -- bash -c "'$BIN' calibrate camera --input '$DATA/zhang' --model zhang --json | tr -d '\n'"
expect 0 '"method": "opencv_calibrate_camera"' -- "$BIN" calibrate camera --input "$DATA/zhang" --method opencv_calibrate_camera --json
expect 0 '"session": "session.json"' -- "$BIN" generate --scene calibration-session --seed 3 --out "$TMP/cs" --json
expect 0 '"rms_px": 0\.(1|2)' -- "$BIN" calibrate camera --input "$TMP/cs/session.json" --model brown --json
expect 2 'castbench: error: .*--model' -- "$BIN" calibrate camera --input "$TMP/cs/session.json" --model fisheye
expect 2 'castbench: error: .*unknown camera method' -- "$BIN" calibrate camera --input "$TMP/cs/session.json" --method nope
expect 2 'castbench: error: .*--param' -- "$BIN" generate --scene calibration-session --seed 3 --out "$TMP/cs2" --param views=2
printf '{"model": [[0,0,0],[1,0,0],[0,1,0],[1,1,0]], "views": [{"image": [[1,1],[2,1],[1,2],[2,2]]}]}' >"$TMP/one_view.json"
expect 2 'castbench: error: .*one_view.json.*at least 3' -- "$BIN" calibrate camera --input "$TMP/one_view.json"
expect 2 'castbench: error: .*not a Zhang folder' -- "$BIN" calibrate camera --input "$TMP"
printf '{"views": [{"T_base_flange": [1,0,0,10, 0,1,0,0, 0,0,1,0, 0,0,0,1]}, {"T_base_flange": [1,0,0,0, 0,0,-1,0, 0,1,0,0, 0,0,0,1]}, {"T_base_flange": [0,0,1,0, 0,1,0,0, -1,0,0,0, 0,0,0,1]}, {"T_base_flange": [0,-1,0,0, 1,0,0,0, 0,0,1,0, 0,0,0,1]}]}' >"$TMP/tcp.json"
expect 0 '"t_flange_tcp"' -- "$BIN" calibrate tcp --input "$TMP/tcp.json" --json
printf '{"views": [{"T_base_flange": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]}, {"T_base_flange": [0,-1,0,0, 1,0,0,0, 0,0,1,0, 0,0,0,1]}, {"T_base_flange": [-1,0,0,0, 0,-1,0,0, 0,0,1,0, 0,0,0,1]}]}' >"$TMP/tcp_axis.json"
expect 2 'castbench: error: .*one axis' -- "$BIN" calibrate tcp --input "$TMP/tcp_axis.json" --json
printf '{"views": [{"T_base_flange": [2,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]}]}' >"$TMP/tcp_bad.json"
expect 2 'castbench: error: .*not rigid' -- "$BIN" calibrate tcp --input "$TMP/tcp_bad.json"
# detect-features: the generated specimen (one plate face, the table, a hole), a plane,
# degenerate and bad input.
expect 0 '"planes": \[\s*\{\s*"point"' -- bash -c "'$BIN' detect-features --input '$TMP/dh/spliced.ply' --json | tr -d '\n'"
expect 0 '"holes": \[\s*\{\s*"center"' -- bash -c "'$BIN' detect-features --input '$TMP/dh/spliced.ply' --json | tr -d '\n'"
expect 0 '"cylinders":\[\]' -- bash -c "'$BIN' detect-features --input '$TMP/plane.xyz' --json --no-holes | tr -d '\n '"
expect 0 '"cylinders":\[\]' -- bash -c "'$BIN' detect-features --input '$TMP/plane.xyz' --json --no-holes --connected-faces | tr -d '\n '"
expect 0 '"termination": "degenerate"' -- "$BIN" detect-features --input "$TMP/line5.xyz" --json
expect 0 '"planes":\[\]' -- bash -c "'$BIN' detect-features --input '$TMP/line5.xyz' --json | tr -d '\n '"
expect 2 'castbench: error: .*unknown segment method' -- "$BIN" detect-features --input "$TMP/plane.xyz" --method nope
expect 2 'castbench: error: .*min-points' -- "$BIN" detect-features --input "$TMP/plane.xyz" --min-points 2
expect 2 'castbench: error: .*no points' -- "$BIN" detect-features --input "$TMP/empty.xyz"
expect 2 'castbench: error: .*not finite' -- "$BIN" detect-features --input "$TMP/nan.xyz"
expect 2 'castbench: error' -- "$BIN" detect-features --input "$TMP/missing.ply"

echo "cli: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
