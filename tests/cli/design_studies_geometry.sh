#!/usr/bin/env bash
# The shipped geometry and actuation design studies with their documented short settings (README
# "Design studies"): forward_swing_r3_vs_r5 (whole), tarsus, foot_path_3d, rom_variants and
# front_beta_moment_arm (two variants each, short runs). Checks what each summary says.
source "$(dirname "$0")/lib/preamble.bash" "$@"
export BLABERUS_IK_CACHE="$tmp/cache"

"$exe" study run scenarios/studies/forward_swing_r3_vs_r5.yaml --out "$tmp/swing" --jobs 2 --quiet || fail "forward_swing_r3_vs_r5 exited $?"
python3 - "$tmp/swing" <<'PY' || fail "forward_swing_r3_vs_r5 summary: $(cat "$tmp"/swing/summary.md)"
import csv, sys
rows = {(r["robot"].rsplit("/", 1)[-1], r["pose.legs.front.beta"]): r for r in csv.DictReader(open(f"{sys.argv[1]}/summary.csv"))}
assert len(rows) == 4 and all(r["status"] == "complete" for r in rows.values()), rows
x = {k: float(r["RF foot x from its BC joint [in]"]) for k, r in rows.items()}
# Figure 92: at beta -45, alpha 45 Robot III's front foot lies further forward than Robot V's
# (its coxa is not inclined); in this model both lie ahead of their BC joints (README).
assert x[("robot3.yaml", "-45 deg")] > x[("robot5.yaml", "-45 deg")] + 1.0, x
assert x[("robot3.yaml", "45 deg")] > x[("robot5.yaml", "45 deg")] + 1.0, x
# beta +45 deg lies outside Robot V's ROM (design: -70..0 deg); the report counts it.
assert rows[("robot5.yaml", "45 deg")]["RF joints outside the ROM"] == "1", rows[("robot5.yaml", "45 deg")]
assert rows[("robot5.yaml", "-45 deg")]["RF joints outside the ROM"] == "0"
PY
[ -s "$tmp/swing/contact_sheet.png" ] || fail "forward_swing_r3_vs_r5: no contact sheet"
ls "$tmp"/swing/variants/*/pose_points.csv >/dev/null || fail "forward_swing_r3_vs_r5: no pose_points.csv"

"$exe" study run scenarios/studies/tarsus.yaml --out "$tmp/tarsus" --jobs 2 --quiet --variants 0,2 \
  --set walking.duration=3s --set walking.settle=1.2s || fail "tarsus exited $?"
python3 - "$tmp/tarsus" <<'PY' || fail "tarsus summary: $(cat "$tmp"/tarsus/summary.md)"
import csv, sys
rows = list(csv.DictReader(open(f"{sys.argv[1]}/summary.csv")))
assert len(rows) == 2 and all(r["status"] == "complete" for r in rows), rows
none, two = rows
# The feet paths come down 1 in with a 1 in tarsus: the body rides higher.
assert float(two["min body height [in]"]) > float(none["min body height [in]"]) + 0.5, (none["min body height [in]"], two["min body height [in]"])
for r in rows:
    assert 0 < float(r["forward velocity [in/s]"]) < 10, r
PY

"$exe" study run scenarios/studies/foot_path_3d.yaml --out "$tmp/bulge" --jobs 2 --quiet --variants 0,2 \
  --set walking.duration=3s --set walking.settle=1.2s || fail "foot_path_3d exited $?"
python3 - "$tmp/bulge" <<'PY' || fail "foot_path_3d summary: $(cat "$tmp"/bulge/summary.md)"
import csv, sys
rows = {r["gait.front.bulge"]: r for r in csv.DictReader(open(f"{sys.argv[1]}/summary.csv"))}
assert set(rows) == {"0 in", "2 in"} and all(r["status"] == "complete" for r in rows.values()), rows
for r in rows.values():
    assert float(r["min CF joint clearance in swing [in]"]) > 0, r
    assert 0 < float(r["forward velocity [in/s]"]) < 10, r
PY

"$exe" study run scenarios/studies/rom_variants.yaml --out "$tmp/rom" --jobs 2 --quiet --variants 0,5 \
  --set walking.duration=3s --set walking.settle=1.2s || fail "rom_variants exited $?"
python3 - "$tmp/rom" <<'PY' || fail "rom_variants summary: $(cat "$tmp"/rom/summary.md)"
import csv, sys
rows = {r["robot.default_rom"]: r for r in csv.DictReader(open(f"{sys.argv[1]}/summary.csv"))}
assert set(rows) == {"design", "tuned"} and all(r["status"] == "complete" for r in rows.values()), rows
for r in rows.values():
    assert 0 < float(r["RF mean foot position error [in]"]) < 5, r
PY

"$exe" study run scenarios/studies/front_beta_moment_arm.yaml --out "$tmp/beta" --jobs 2 --quiet --variants 1,5 \
  --set walking.duration=2s --set walking.settle=1s || fail "front_beta_moment_arm exited $?"
python3 - "$tmp/beta" <<'PY' || fail "front_beta_moment_arm summary: $(cat "$tmp"/beta/summary.md)"
import csv, sys
rows = {(r["robot.pneumatics.joints.front.beta.flexor.moment_arm"], r["robot.pneumatics.joints.front.beta.extensor.moment_arm"]): r
        for r in csv.DictReader(open(f"{sys.argv[1]}/summary.csv"))}
assert set(rows) == {("1 in", "0.25 in"), ("0.25 in", "1 in")} and all(r["status"] == "complete" for r in rows.values()), rows
use = {k: float(r["RF.beta standing torque / capacity [%]"]) for k, r in rows.items()}
# Standing loads RF.beta toward larger angles, the flexor's side: a quarter of the flexor's arm
# costs about four times the capacity share (force x arm), a quarter of the extensor's none.
assert use[("0.25 in", "1 in")] > 3 * use[("1 in", "0.25 in")], use
for r in rows.values():
    assert r["fell"] == "0" and float(r["min body height [in]"]) > 6, r
PY
echo "design_studies_geometry: forward_swing_r3_vs_r5 (4 poses), tarsus, foot_path_3d, rom_variants, front_beta_moment_arm (2 variants each, short)"
