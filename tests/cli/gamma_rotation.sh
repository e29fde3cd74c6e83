#!/usr/bin/env bash
# The gamma rotation test (README "Design studies", seed 9.5.3) with its documented short
# settings: gamma turned 0.3 rad inward, not at all and 0.3 rad outward, standing, on Robot V and
# on the cockroach model. Checks the summary's directions (seed figure 109: outward needs more
# torque, inward reduces stability; Robot V follows the first, the cockroach model the second)
# and that a bad offset is refused at its key.
source "$(dirname "$0")/lib/preamble.bash" "$@"
"$exe" study run scenarios/studies/gamma_rotation_test.yaml --out "$tmp/gamma" --jobs 2 --quiet --variants 0,1,6,7,12,13 \
  --set walking.duration=2s --set walking.settle=1.5s || fail "gamma_rotation_test exited $?"
python3 - "$tmp/gamma" <<'PY' || fail "gamma_rotation_test summary: $(cat "$tmp"/gamma/summary.md)"
import csv, sys
rows = list(csv.DictReader(open(f"{sys.argv[1]}/summary.csv")))
assert len(rows) == 6 and all(r["status"] == "complete" for r in rows), [(r["variant"], r["status"]) for r in rows]
def robot(r):
    return "cockroach" if "cockroach" in r["robot"] else "robot5"
by = {(robot(r), r["walking.initial.offsets.gamma"]): r for r in rows}
assert set(by) == {(b, o) for b in ("robot5", "cockroach") for o in ("-0.3 rad", "0 rad", "0.3 rad")}, list(by)
statics = "total |joint torque| standing, inverse statics at the start pose [N*m]"
sim = "total |joint torque| standing, simulation mean after settle [N*m]"
margin = "static stability margin, six feet at the start pose [in]"
v = lambda b, o, k: float(by[(b, o)][k])
for b in ("robot5", "cockroach"):
    for o in ("-0.3 rad", "0 rad", "0.3 rad"):
        assert 20 < v(b, o, statics) < 200 and 20 < v(b, o, sim) < 200, (b, o, by[(b, o)])
        assert v(b, o, margin) > 0, (b, o, "stands inside its feet")
        assert float(by[(b, o)]["min body height [in]"]) > 4, (b, o, "did not collapse")
# Robot V (its two front gamma joints): turned outward the inverse statics needs more torque than
# turned inward, as the seed's figure 109, and the margin grows with the front feet going forward.
assert v("robot5", "0.3 rad", statics) > v("robot5", "0 rad", statics) > v("robot5", "-0.3 rad", statics), [v("robot5", o, statics) for o in ("-0.3 rad", "0 rad", "0.3 rad")]
assert v("robot5", "0.3 rad", margin) > v("robot5", "-0.3 rad", margin)
# The cockroach model (six gamma joints): turned inward its feet come in and the tripod's margin
# shrinks (the seed: "reduces the stability"); the six feet's margin is largest near the pose.
tri = "static stability margin, tripod RF LM RR [in]"
assert v("cockroach", "-0.3 rad", tri) < v("cockroach", "0 rad", tri) < v("cockroach", "0.3 rad", tri), [v("cockroach", o, tri) for o in ("-0.3 rad", "0 rad", "0.3 rad")]
assert v("cockroach", "-0.3 rad", margin) < v("cockroach", "0 rad", margin) > v("cockroach", "0.3 rad", margin)
# ... but its torque falls outward, against figure 109 (README "Design studies" reads why).
assert v("cockroach", "0.3 rad", statics) < v("cockroach", "-0.3 rad", statics), [v("cockroach", o, statics) for o in ("-0.3 rad", "0.3 rad")]
PY
# An offset beyond Robot V's ROM, or on a joint no leg has, is exit 2 at its key, before any run.
set +e
out="$("$exe" run scenarios/standing.yaml --out "$tmp/bad" --set "walking.initial.offsets={gamma: 0.5 rad}" 2>&1)"; rc=$?
set -e
[ "$rc" -eq 2 ] || fail "an offset beyond the ROM: exit $rc, expected 2 ($out)"
grep -q "walking.initial.offsets.gamma" <<<"$out" && grep -q "outside its ROM" <<<"$out" || fail "no key or reason: $out"
[ ! -e "$tmp/bad" ] || fail "bad input made a run folder"
set +e
out="$("$exe" run scenarios/standing.yaml --out "$tmp/bad2" --set "walking.initial.offsets={gama: 0.1 rad}" 2>&1)"; rc=$?
set -e
[ "$rc" -eq 2 ] && grep -q "no leg of Robot V has a joint 'gama'" <<<"$out" || fail "an unknown joint: exit $rc ($out)"
echo "gamma_rotation: 6 of 14 variants, short; the directions the README reports; bad offsets refused"
