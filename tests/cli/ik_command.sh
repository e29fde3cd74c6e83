#!/usr/bin/env bash
# `blaberus ik solve` (text and --json, both methods, every status a user meets), `ik train`
# on a small box (the weights it writes load and solve), a short ik_validation run, and bad
# input (exit 2, nothing written).
set -euo pipefail
exe="$1"; root="$2"
cd "$root"
fail() { echo "FAIL: $*" >&2; exit 1; }
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT

for cmd in "ik" "ik solve" "ik train"; do
  h="$("$exe" $cmd --help)"
  grep -q "Example" <<<"$h" || [ "$cmd" = "ik" ] || fail "'blaberus $cmd --help' shows no example"
done

out="$("$exe" ik solve --leg RF --target "x=0in y=-10in z=-8.8125in")"
grep -q "status: ok" <<<"$out" || fail "ik solve text: $out"
json="$("$exe" ik solve --leg RF --target "x=0in y=-10in z=-8.8125in" --json)"
python3 - "$json" <<'PY'
import json, sys
j = json.loads(sys.argv[1])
assert j["status"] == "ok", j
assert abs(j["foot_in"][0]) < 1e-6 and abs(j["foot_in"][1] + 10) < 1e-6 and abs(j["foot_in"][2] + 8.8125) < 1e-6, j
assert set(j["angles_deg"]) == {"gamma", "beta", "alpha", "cf", "ft"}
PY
json="$("$exe" ik solve --leg LR --target "x=-30in y=10in z=-8in" --json)"
python3 -c 'import json,sys; j=json.loads(sys.argv[1]); assert j["status"] == "unreachable" and j["error_m"] > 0.3, j' "$json"
json="$("$exe" ik solve --leg RM --target "x=-5in, y=-12in, z=-7in" --method nn --weights scenarios/ik/robot5_middle.json --json)"
python3 -c 'import json,sys; j=json.loads(sys.argv[1]); assert j["error_m"] < 0.05*0.0254, j' "$json"

expect2() {
  set +e; o="$("$exe" "$@" 2>&1)"; rc=$?; set -e
  [ "$rc" -eq 2 ] || fail "expected exit 2 from '$*', got $rc: $o"
  echo "$o"
}
o=$(expect2 ik solve --leg RM --target "x=-5in y=-12in z=-7in" --method nn --weights scenarios/ik/robot5_front.json)
grep -q "front leg" <<<"$o" || fail "mismatched weights: $o"
o=$(expect2 ik solve --leg RF --target "x=0in y=-10in")
grep -q "no z given" <<<"$o" || fail "missing z: $o"
o=$(expect2 ik solve --leg RF --target "x=0 y=-10in z=-8in")
grep -q "x" <<<"$o" || fail "unitless x: $o"
o=$(expect2 ik solve --leg RF --target "x=0in y=-10in z=-8in" --method nn)
grep -q "needs --weights" <<<"$o" || fail "nn without weights: $o"
o=$(expect2 ik solve --leg RF --target "x=0in y=-10in z=-8in" --method nn --weights scenarios/ik/robot5_front.json --rom desired)
grep -q "ROM set 'design'" <<<"$o" || fail "other ROM set: $o"

# Train on a small rear box, without installing; the weights load and solve.
"$exe" ik train scenarios/ik_train_rear.yaml --no-install --quiet --out "$tmp/train" \
  --set 'ik_train.box={x: [-14 in, -10 in], y: [-10.75 in, -9.25 in], z: [-9 in, -6 in], spacing: 0.5 in}' \
  --set ik_train.max_iterations=30 --set ik_train.restarts=1
[ -f "$tmp/train/weights.json" ] || fail "ik train wrote no weights.json"
[ -f "$tmp/train/ik_grid_RR.csv" ] || fail "ik train wrote no grid CSV"
head -1 "$tmp/train/ik_grid_RR.csv" | grep -q "status" || fail "grid CSV header"
json="$("$exe" ik solve --leg RR --target "x=-12in y=-10in z=-8in" --method nn --weights "$tmp/train/weights.json" --json)"
python3 -c 'import json,sys; j=json.loads(sys.argv[1]); assert j["error_m"] < 0.2*0.0254, j' "$json"
o=$(expect2 ik train scenarios/ik_validation.yaml --no-install)
grep -q "ik_train" <<<"$o" || fail "ik train of a non-training scenario: $o"

# A short validation run with both methods and the seed's networks.
"$exe" run scenarios/ik_validation.yaml --quiet --out "$tmp/val" --set ik_validation.samples=24
python3 - "$tmp/val" <<'PY'
import json, sys, os
d = sys.argv[1]
t = json.load(open(os.path.join(d, "ik_errors.json")))
assert set(t) == {"RF", "RM", "RR"}, t.keys()
for leg in t:
    assert t[leg]["mmp"]["x"]["max_abs_in"] < 1e-5, t[leg]["mmp"]
    for a in "xyz":
        assert t[leg]["nn"][a]["max_abs_in"] <= 0.05, (leg, a, t[leg]["nn"])
assert "seed_nn" in t["RM"] and "seed_nn" in t["RR"]
m = json.load(open(os.path.join(d, "metrics.json")))
assert "RF nn max |error| x" in m and m["RF nn max |error| x"]["seed"].startswith("-0.2")
for f in ["ik_path_RF.png", "ik_error_RR.png"]:
    assert os.path.getsize(os.path.join(d, "figures", f)) > 1000, f
PY

# A scenario whose networks are missing or unfitting: exit 2 before any run folder exists.
o=$(expect2 run scenarios/ik_validation.yaml --out "$tmp/bad1" --set ik.weights.middle=ik/robot5_front.json)
grep -q "middle" <<<"$o" || fail "unfitting weights in a scenario: $o"
[ ! -e "$tmp/bad1" ] || fail "a run folder was made for bad input"
o=$(expect2 run scenarios/ik_validation.yaml --out "$tmp/bad2" --set ik.weights.rear=ik/nothing.json)
grep -q "not found" <<<"$o" || fail "missing weights file: $o"
o=$(expect2 run scenarios/ik_reachable_grids.yaml --out "$tmp/bad3" --set ik.mmp.stiffness_scale.knee=2)
grep -q "knee" <<<"$o" || fail "unknown joint in stiffness_scale: $o"
echo "ik command: all checks passed"
