#!/usr/bin/env bash
# Stance force control (joint_control.kind stance_force) end to end:
#   - ground walking on Bullet: the run completes, walking_metrics.json has the stance controller's
#     counters (touch-downs from the measured feet, no pressure demand step above 20 kPa per period)
#     and the report its rows;
#   - air walking through the board emulator over udp (the real robot's plant): completes, the loop
#     ran every cycle, no frame dropped, no muscle ever had inlet and outlet open together;
#   - stance_force where it cannot apply (joint_step) is refused with exit 2 naming the key.
source "$(dirname "$0")/lib/preamble.bash" "$@"
source "$(dirname "$0")/lib/board.bash"
trap 'kill "${board_pid:-0}" 2>/dev/null || true; rm -rf "$tmp"' EXIT

"$exe" run scenarios/stance_ground_walking_tripod.yaml --set walking.duration=4s --set render=null --out "$tmp/ground" --quiet \
  || fail "the ground run exited $?"
python3 - "$tmp/ground" <<'PY' || fail "ground walking under stance control"
import json, sys
d = sys.argv[1]
assert json.load(open(f"{d}/manifest.json"))["status"] == "complete"
w = json.load(open(f"{d}/walking_metrics.json"))
sc = w["stance_control"]
assert sc["ticks"] == 4000, sc
assert sc["touchdowns"] >= 6 and sc["liftoffs"] >= 3, sc
assert 0 < sc["largest_demand_step_kpa"] <= 20.0 + 1e-9, sc
assert "measured foot height" in sc["touchdown_detection"]
fv = w["forward_velocity"]
assert fv["stroke_speed_in_per_s"] > 0 and "ground_over_stroke" in fv, fv
header = [c.split(" [")[0] for c in open(f"{d}/signals.csv").readline().strip().split(",")]
for s in ("leg.RF.force_control", "leg.RR.normal_force", "joint.RF.cf.p_demand.flexor", "stance_control.body_pitch"):
    assert s in header, s
report = open(f"{d}/report.md").read()
assert "stance control: touch-downs" in report and "ground speed / stroke speed" in report
PY

# The 3-D swing path (gait.<type>.bulge) under stance control: the swing targets bulge outward, the run completes.
"$exe" run scenarios/stance_ground_walking_tripod.yaml --set walking.duration=4s --set render=null --set gait.front.bulge=2in \
  --set gait.middle.bulge=2in --set gait.rear.bulge=2in --out "$tmp/bulge" --quiet || fail "the 3-D swing run exited $?"
python3 - "$tmp/ground" "$tmp/bulge" <<'PY' || fail "the 3-D swing under stance control"
import csv, json, sys
def outward(d):  # the right front foot target's most outward y [m] (right legs: negative y)
    rows = csv.reader(open(f"{d}/signals.csv"))
    names = [c.split(" [")[0] for c in next(rows)]
    i = names.index("leg.RF.target.y")
    return min(float(r[i]) for r in rows)
flat, bulged = outward(sys.argv[1]), outward(sys.argv[2])
assert flat - bulged > 1.5 * 0.0254, (flat, bulged)
assert json.load(open(f"{sys.argv[2]}/manifest.json"))["status"] == "complete"
assert json.load(open(f"{sys.argv[2]}/walking_metrics.json"))["stance_control"]["touchdowns"] >= 6
PY

# The comparison study's short form (the README shows it): two variants, 3 s each.
"$exe" study run scenarios/studies/stance_control_comparison.yaml --out "$tmp/study" --jobs 2 --quiet --variants 0,2 --set walking.duration=3s --set walking.settle=1.2s \
  || fail "the comparison study exited $?"
python3 - "$tmp/study" <<'PY' || fail "the comparison study's summary"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1] + "/summary.csv")))
assert len(rows) == 2, rows
kinds = {r["joint_control.kind"] for r in rows}
assert kinds == {"p", "stance_force"}, kinds
for r in rows:
    assert r["status"] == "complete", r
    float(r["ground speed / stroke speed [%]"])
PY

# The Cruse network over seeds, short form: two seeds of one variant are two runs.
"$exe" study run scenarios/studies/stance_control_cruse_seeds.yaml --out "$tmp/seeds" --jobs 2 --quiet --variants 4,5 --set walking.duration=3s --set walking.settle=1.2s \
  || fail "the Cruse seed study exited $?"
python3 - "$tmp/seeds" <<'PY' || fail "the Cruse seed study's summary"
import csv, os, sys
d = sys.argv[1]
rows = list(csv.DictReader(open(d + "/summary.csv")))
assert [r["seed"] for r in rows] == ["11", "12"], rows
assert {r["joint_control.kind"] for r in rows} == {"stance_force"}, rows
assert all(r["status"] == "complete" for r in rows), rows
assert os.path.getsize(d + "/figures/forward_velocity.png") > 5000
PY

key="$tmp/board.key"
"$exe" hw keygen "$key" > /dev/null
common=(--set joint_control.kind=stance_force --set hardware.pressurisation.ramp=false --set hardware.realtime.fifo=false
        --set hardware.realtime.lock_memory=false --set "hardware.transport.key_file=$key" --set hardware.transport.udp.port=47510
        --set hardware.transport.udp.local_port=47511 --set walking.duration=3s --set walking.settle=1s)
start_board scenarios/hardware_air_walking.yaml "${common[@]}" --summary "$tmp/board.json"
"$exe" run scenarios/hardware_air_walking.yaml "${common[@]}" --out "$tmp/hw" --quiet || fail "the hardware run exited $?: $(cat "$tmp/board.log")"
stop_board
python3 - "$tmp/hw" "$tmp/board.json" <<'PY' || fail "air walking under stance control through the board emulator"
import json, sys
d, board = sys.argv[1], json.load(open(sys.argv[2]))
assert json.load(open(f"{d}/manifest.json"))["status"] == "complete"
w = json.load(open(f"{d}/walking_metrics.json"))
assert w["hardware"]["loop"]["cycles"] == 3000 and w["hardware"]["link"]["dropped"] == 0, w["hardware"]
assert w["stance_control"]["ticks"] == 3000 and w["stance_control"]["largest_demand_step_kpa"] <= 20.0 + 1e-9, w["stance_control"]
assert board["muscle_frames_with_inlet_and_outlet_open"] == 0, board
assert board["link"]["dropped"] == 0, board["link"]
PY

set +e; "$exe" run scenarios/joint_step.yaml --set joint_control.kind=stance_force --out "$tmp/step" > "$tmp/out" 2>&1; rc=$?; set -e
[ "$rc" = 2 ] && grep -q "joint_control.kind" "$tmp/out" && grep -q "stance_force" "$tmp/out" || fail "joint_step with stance_force: exit $rc, $(cat "$tmp/out")"
[ ! -e "$tmp/step/manifest.json" ] || fail "a refused run left a run folder"
echo "stance control: ground, hardware and refusal checks passed"
