#!/usr/bin/env bash
# End-to-end checks of `castbench calibrate hand-eye`: JSON fields, recovery of the generated
# truth, pose-pair input (closed forms only), and bad input as exit 2 naming the problem.
# Usage: cli_handeye_test.sh path/to/castbench
set -u
BIN=$1
source "$(dirname "$0")/cli_lib.sh"

"$BIN" generate --scene calibration-session --seed 3 --out "$TMP/s" --param views=10 \
  --param accuracy_mm=0 --param accuracy_deg=0 >/dev/null || { echo "generate failed"; exit 1; }
S=$TMP/s/session.json

expect 0 '"T_flange_camera"' -- "$BIN" calibrate hand-eye --input "$S" --json
expect 0 '"method": "ml"' -- "$BIN" calibrate hand-eye --input "$S" --json
expect 0 '"rms_px": 0\.[0-3]' -- "$BIN" calibrate hand-eye --input "$S" --json
expect 0 '"K"' -- "$BIN" calibrate hand-eye --input "$S" --method park --json
expect 0 '"method": "opencv_shah"' -- "$BIN" calibrate hand-eye --input "$S" --method opencv_shah --json
expect 0 'T_flange_camera' -- "$BIN" calibrate hand-eye --input "$S" --pixel-sigma 0.2 --robot-sigma 0,0

# The answer against the truth: ml within 1 mm and 0.1 degree on this 10-view session.
python3 - "$BIN" "$S" "$TMP/s/truth.json" <<'PY' && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: ml vs truth"; }
import json, math, subprocess, sys
out = json.loads(subprocess.check_output([sys.argv[1], "calibrate", "hand-eye", "--input", sys.argv[2], "--json"]))
truth = json.load(open(sys.argv[3]))
X, T = out["T_flange_camera"], truth["T_flange_camera"]
dt = math.sqrt(sum((X[4 * r + 3] - T[4 * r + 3]) ** 2 for r in range(3)))
tr = sum(X[4 * r + c] * T[4 * r + c] for r in range(3) for c in range(3))
ang = math.degrees(math.acos(max(-1.0, min(1.0, (tr - 1) / 2))))
print("ml vs truth:", dt, "mm", ang, "deg")
sys.exit(0 if dt < 1.0 and ang < 0.1 else 1)
PY

# Pose pairs: the truth's T_camera_target per view instead of the image points.
python3 - "$S" "$TMP/s/truth.json" "$TMP" <<'PY'
import json, sys
s = json.load(open(sys.argv[1])); t = json.load(open(sys.argv[2])); d = sys.argv[3]
pairs = {"image_size": s["image_size"], "model": s["model"], "views": [{"T_base_flange": v["T_base_flange"], "T_camera_target": tv["T_camera_target"]}
                   for v, tv in zip(s["views"], t["views"])]}
json.dump(pairs, open(d + "/pairs.json", "w"))
two = dict(pairs); two["views"] = pairs["views"][:2]
json.dump(two, open(d + "/two.json", "w"))
# Motions all about one axis: view k = rotation by 10k degrees about z of view 0.
import math
def mul(a, b):
    return [sum(a[4 * r + k] * b[4 * k + c] for k in range(4)) for r in range(4) for c in range(4)]
v0 = pairs["views"][0]
par = []
for k in range(5):
    c, sn = math.cos(math.radians(10 * k)), math.sin(math.radians(10 * k))
    R = [c, -sn, 0, 5.0 * k, sn, c, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]
    par.append({"T_base_flange": mul(R, v0["T_base_flange"]), "T_camera_target": v0["T_camera_target"]})
par_s = dict(pairs); par_s["views"] = par
json.dump(par_s, open(d + "/parallel.json", "w"))
bad = json.loads(json.dumps(s)); bad["views"][1]["T_base_flange"][0] = 2.0
json.dump(bad, open(d + "/nonrigid.json", "w"))
short = json.loads(json.dumps(s)); short["views"][2]["image"] = short["views"][2]["image"][:3]
json.dump(short, open(d + "/short.json", "w"))
PY
expect 0 '"method": "shah"' -- "$BIN" calibrate hand-eye --input "$TMP/pairs.json" --method shah --json
expect 0 '"K": null' -- "$BIN" calibrate hand-eye --input "$TMP/pairs.json" --method daniilidis --json
expect 2 'castbench: error: .*ml needs image points' -- "$BIN" calibrate hand-eye --input "$TMP/pairs.json"
expect 2 'castbench: error: .*at least 3' -- "$BIN" calibrate hand-eye --input "$TMP/two.json" --method park
expect 2 'castbench: error: .*parallel axes' -- "$BIN" calibrate hand-eye --input "$TMP/parallel.json" --method tsai
expect 2 'castbench: error: .*rigid' -- "$BIN" calibrate hand-eye --input "$TMP/nonrigid.json"
expect 2 'castbench: error: .*views\[2\]' -- "$BIN" calibrate hand-eye --input "$TMP/short.json"
expect 2 'castbench: error: .*unknown hand-eye method' -- "$BIN" calibrate hand-eye --input "$S" --method nope
expect 2 'castbench: error: .*--robot-sigma' -- "$BIN" calibrate hand-eye --input "$S" --robot-sigma 0.06
expect 2 'castbench: error: .*--robot-sigma' -- "$BIN" calibrate hand-eye --input "$S" --robot-sigma 0.06,-1
expect 2 'castbench: error: .*--pixel-sigma' -- "$BIN" calibrate hand-eye --input "$S" --pixel-sigma 0
expect 2 'castbench: error' -- "$BIN" calibrate hand-eye --input "$TMP/missing.json"

echo "cli_handeye: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
