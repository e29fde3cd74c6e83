#!/usr/bin/env bash
# `blaberus fk` (text and --json), `--help` of every command, and argument errors (exit 2).
set -euo pipefail
exe="$1"; root="$2"
cd "$root"
fail() { echo "FAIL: $*" >&2; exit 1; }

out="$("$exe" fk --robot scenarios/robots/robot5.yaml --leg RF --angles "gamma=-30deg beta=-50deg alpha=30deg cf=10deg ft=0deg")"
grep -q "foot (BC frame)" <<<"$out" || fail "fk text output: $out"
json="$("$exe" fk --robot scenarios/robots/robot5.yaml --leg RR --angles "beta=0deg cf=0deg ft=0deg" --convention yobotics --json)"
python3 - "$json" <<'PY'
import json, sys
j = json.loads(sys.argv[1])
foot = j["points"]["foot"]["bc_frame_in"]
# The seed appendix's forward_rr at all-zero input angles.
want = [-6.196655798, -16.611241236, -2.75]
assert all(abs(a - b) < 1e-6 for a, b in zip(foot, want)), foot
assert abs(j["points"]["foot"]["bc_frame_m"][2] + 2.75 * 0.0254) < 1e-12
assert set(j["points"]) == {"bc", "coxa_I_end", "cf", "ft", "foot"}
PY

for cmd in "" run fk validate resolve schema plot; do
  h="$("$exe" $cmd --help)"
  grep -q "Example" <<<"$h" || fail "'blaberus $cmd --help' shows no example"
done

expect2() {
  set +e; o="$("$exe" "$@" 2>&1)"; rc=$?; set -e
  [ "$rc" -eq 2 ] || fail "expected exit 2 from '$*', got $rc: $o"
  echo "$o"
}
o="$(expect2 fk --leg RF --angles "gamma=-30deg beta=-50deg")"; grep -q "no angle given for joint alpha" <<<"$o" || fail "missing joint not named: $o"
o="$(expect2 fk --leg RF --angles "gamma=-30 beta=-50deg alpha=30deg cf=10deg ft=0deg")"; grep -q "has no unit" <<<"$o" || fail "bare number accepted: $o"
o="$(expect2 fk --leg XX --angles "beta=0deg")"; grep -q "unknown leg 'XX'" <<<"$o" || fail "unknown leg not named: $o"
expect2 run no/such/file.yaml >/dev/null
o="$(expect2 fk --leg RF --angles "gamma=0deg beta=0deg alpha=0deg cf=0deg ft=0deg" --set robot.legs.front.femur=5deg)"; grep -q "expected a length" <<<"$o" || fail "wrong-unit --set accepted: $o"
"$exe" validate scenarios/*.yaml >/dev/null || fail "a shipped scenario does not validate"
echo "fk_and_help: all checks passed"
