#!/usr/bin/env bash
# Angles written in the cockroach convention (the seed's equation 46), not only read from it:
# `fk --angles-out` and a walking run's joint_angles_<convention>.csv; an unknown convention is
# refused at its key.
source "$(dirname "$0")/lib/preamble.bash" "$@"
out=$("$exe" fk --leg RF --angles "gamma=-30deg beta=-50deg alpha=30deg cf=10deg ft=0deg" --angles-out cockroach)
grep -q "angles in the cockroach convention: gamma=-30.0000deg beta=-50.0000deg alpha=30.0000deg cf=100.0000deg ft=-90.0000deg" <<<"$out" \
  || fail "fk --angles-out cockroach: $out"
# Read back in that convention, the same foot.
foot=$(grep "^foot" <<<"$out")
back=$("$exe" fk --leg RF --convention cockroach --angles "gamma=-30deg beta=-50deg alpha=30deg cf=100deg ft=-90deg" | grep "^foot")
[ "$foot" = "$back" ] || fail "round trip: '$foot' vs '$back'"

"$exe" run scenarios/air_walking_tripod.yaml --set walking.duration=1s --set walking.settle=0.5s --set render=null \
  --set "output.joint_angle_conventions=[cockroach, engine]" --out "$tmp/run" >"$tmp/log" 2>&1 || fail "run: $(cat "$tmp/log")"
python3 - "$tmp/run" <<'PY' || fail "joint_angles csv"
import csv, sys
d = sys.argv[1]
roach = list(csv.DictReader(open(f"{d}/joint_angles_cockroach.csv")))
eng = list(csv.DictReader(open(f"{d}/joint_angles_engine.csv")))
assert len(roach) == len(eng) > 50, (len(roach), len(eng))
assert len(roach[0]) == 1 + 2 * 24, len(roach[0])
for a, b in zip(roach, eng):
    assert a["t_s"] == b["t_s"]
    for leg, s in (("RF", 1), ("LF", -1), ("RM", 1), ("LR", -1)):
        for col in ("q_deg", "q_des_deg"):
            assert abs(float(a[f"{leg}.cf.{col}"]) - float(b[f"{leg}.cf.{col}"]) - s * 90) < 1e-6, (leg, a, b)
            assert abs(float(a[f"{leg}.ft.{col}"]) - float(b[f"{leg}.ft.{col}"]) + s * 90) < 1e-6, (leg, a, b)
    assert abs(float(a["RF.gamma.q_deg"]) - float(b["RF.gamma.q_deg"])) < 1e-9
    assert abs(float(a["RF.beta.q_deg"]) - float(b["RF.beta.q_deg"])) < 1e-9
PY
set +e
"$exe" validate scenarios/air_walking_tripod.yaml --set "output.joint_angle_conventions=[roach]" >"$tmp/bad" 2>&1; rc=$?
set -e
[ "$rc" -eq 2 ] && grep -q "output.joint_angle_conventions.*no angle convention 'roach'" "$tmp/bad" || fail "bad convention: exit $rc: $(cat "$tmp/bad")"
echo "cockroach_convention: fk and joint_angles_<convention>.csv write equation 46's angles"
