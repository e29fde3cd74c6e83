#!/usr/bin/env bash
# `blaberus validate` on robot files: recognised as robot files (no `task`, legs described) and
# checked as such, every ROM set, the pneumatics and the meshes; no bogus unknown keys.
set -euo pipefail
exe="$1"; root="$2"
cd "$root"
fail() { echo "FAIL: $*" >&2; exit 1; }
out="$("$exe" validate scenarios/robots/*.yaml scenarios/air_walking_tripod.yaml 2>&1)" || fail "validate refused the shipped files: $out"
for f in scenarios/robots/*.yaml; do
  grep -qF "$f: ok (robot file)" <<<"$out" || fail "$f not checked as a robot file: $out"
done
grep -qF "scenarios/air_walking_tripod.yaml: ok" <<<"$out" || fail "the scenario beside them: $out"
! grep -q "unknown key" <<<"$out" || fail "bogus unknown keys: $out"
set +e
bad="$("$exe" validate --robot scenarios/robots/robot5.yaml --set robot.legs.front.femur=2in 2>&1)"; rc=$?
set -e
[ "$rc" -eq 2 ] || fail "a robot file with a wrong femur should exit 2, got $rc: $bad"
grep -q "robot5.yaml:[0-9]*:[0-9]*: error: 'robot.legs.front" <<<"$bad" || fail "the error names file:line and key: $bad"
[ "$(grep -c "error:" <<<"$bad")" -eq 1 ] || fail "one problem is said once: $bad"
echo "validate_robot: ok"
