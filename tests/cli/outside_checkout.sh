#!/usr/bin/env bash
# Commands with a default robot file (or data file) work from any directory: the defaults are
# the shipped files of the engine's source tree, and a --robot that does not exist is an error
# naming the option.
set -euo pipefail
exe="$1"
tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT
cd "$tmp"
fail() { echo "FAIL: $*" >&2; exit 1; }
"$exe" fk --leg RF --angles "gamma=0deg beta=0deg alpha=0deg cf=0deg ft=0deg" --json >fk.json || fail "fk outside the checkout"
python3 -c "import json; j=json.load(open('fk.json')); assert j['leg'] == 'RF', j" || fail "fk output: $(head -c 300 fk.json)"
"$exe" ik solve --leg RF --target "x=0in y=-10in z=-8.8125in" --json >ik.json || fail "ik solve outside the checkout"
"$exe" export urdf -o robot5.urdf >/dev/null || fail "export urdf outside the checkout"
[ -s robot5.urdf ] || fail "no URDF"
"$exe" pneumatics fit --json >fit.json || fail "pneumatics fit outside the checkout"
set +e
out="$("$exe" fk --robot nope.yaml --leg RF --angles "gamma=0deg" 2>&1)"; rc=$?
set -e
[ "$rc" -eq 2 ] || fail "a missing --robot should exit 2, got $rc"
grep -q -- "--robot" <<<"$out" || fail "the error does not name --robot: $out"
echo "outside_checkout: ok"
