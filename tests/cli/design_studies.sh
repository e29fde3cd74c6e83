#!/usr/bin/env bash
# The shipped design studies with their documented short settings (README "Design studies"):
# the coxa redesign on its two ends (Robot V's inclined coxa and Robot III's straight one, a
# front-leg IK network trained for the straight one through the cache) and the tensioning
# reflex off and on at the shipped collapse force. Checks what each summary says.
source "$(dirname "$0")/lib/preamble.bash" "$@"
export BLABERUS_IK_CACHE="$tmp/cache"
"$exe" study run scenarios/studies/coxa_redesign.yaml --out "$tmp/coxa" --jobs 2 --quiet --variants 0,4 \
  --set walking.duration=3s --set walking.settle=1.2s --set ik.cache.max_iterations=20 --set ik.cache.restarts=1 --set ik.cache.hidden=8 \
  --set "ik.cache.front={x: [-1 in, 9 in], y: [-11 in, -9 in], z: [-10 in, -4 in], spacing: 1 in}" || fail "coxa_redesign exited $?"
python3 - "$tmp/coxa" <<'PY' || fail "coxa_redesign summary: $(cat "$tmp"/coxa/summary.md)"
import csv, json, sys
d = sys.argv[1]
plan = json.load(open(f"{d}/study.json"))
assert plan["command_line"]["variants"] == [0, 4], plan["command_line"]
rows = {r["robot.legs.front.coxa_inclination"]: r for r in csv.DictReader(open(f"{d}/summary.csv"))}
assert set(rows) == {"32.16226 deg", "0 deg"}, list(rows)
assert all(r["status"] == "complete" for r in rows.values())
inclined, straight = rows["32.16226 deg"], rows["0 deg"]
cf = "RF min CF joint clearance in swing [in]"
# The straight coxa keeps the front CF joint higher in swing (seed 9.4.1: the inclined coxa's beta axis lowers it).
assert float(straight[cf]) > float(inclined[cf]) + 0.5, (inclined[cf], straight[cf])
assert float(straight["min CF joint clearance in swing [in]"]) <= float(straight[cf]), straight
for r in rows.values():
    assert 0 < float(r["forward velocity [in/s]"]) < 10, r
    assert float(r["min body height [in]"]) > 4, r
PY
[ "$(ls "$tmp"/cache/front-*.json | wc -l)" -eq 1 ] || fail "one front network for the straight coxa: $(ls "$tmp"/cache)"
[ -s "$tmp/coxa/contact_sheet.png" ] || fail "coxa_redesign: no contact sheet of the variants side by side"

"$exe" study run scenarios/studies/tensioning_reflex.yaml --out "$tmp/reflex" --jobs 2 --quiet --variants 2,3 --set walking.duration=1.5s \
  || fail "tensioning_reflex exited $?"
python3 - "$tmp/reflex" <<'PY' || fail "tensioning_reflex summary: $(cat "$tmp"/reflex/summary.md)"
import csv, sys
rows = {r["pneumatics.tensioning_reflex"]: r for r in csv.DictReader(open(f"{sys.argv[1]}/summary.csv"))}
assert set(rows) == {"false", "true"} and all(r["status"] == "complete" for r in rows.values()), rows
assert all(r["robot.pneumatics.muscle_types.dmsp20.buckling.collapse_force"] == "45 N" for r in rows.values())
for j in ("gamma", "beta", "alpha", "cf", "ft"):
    for r in rows.values():
        assert 0 < float(r[f"RF.{j} mean |error| [deg]"]) < 30, (j, r)
# From the start pose's precharge the reflex fills the lines below their minimum at once (the
# first 1.5 s track better) and then holds their outlets shut instead of venting: less air.
foot = "RF mean foot position error [in]"
assert float(rows["true"][foot]) < 0.9 * float(rows["false"][foot]), (rows["true"][foot], rows["false"][foot])
air = "air per second at standard conditions [L/s]"
assert float(rows["true"][air]) < float(rows["false"][air]), (rows["true"][air], rows["false"][air])
PY
"$exe" study run scenarios/studies/actuator_capacity.yaml --out "$tmp/capacity" --jobs 2 --quiet --set walking.duration=3s --set walking.settle=1.2s \
  || fail "actuator_capacity exited $?"
python3 - "$tmp/capacity" <<'PY' || fail "actuator_capacity summary: $(cat "$tmp"/capacity/summary.md)"
import csv, json, sys
d = sys.argv[1]
rows = {r["robot.pneumatics.moment_arm_scale"]: r for r in csv.DictReader(open(f"{d}/summary.csv"))}
assert set(rows) == {"0.75", "1", "1.25"} and all(r["status"] == "complete" for r in rows.values()), rows
use = {k: float(r["standing torque / capacity, worst joint [%]"]) for k, r in rows.items()}
# Longer arms give more torque at the start pose: the worst joint's share falls.
assert use["0.75"] > use["1"] > use["1.25"] > 0, use
assert rows["1"]["joints short of torque standing, at the start pose"] == "0", rows["1"]
PY
echo "design_studies: coxa_redesign (2 of 5 variants), tensioning_reflex (2 of 6) and actuator_capacity (3, short) as documented"
