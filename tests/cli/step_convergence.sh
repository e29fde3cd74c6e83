#!/usr/bin/env bash
# The convergence test (issue 21): ground walking at the default physics step against the 0.25 ms
# reference, short (6 s, 8 runs per step that differ by 1e-4 of the joint damping), every metric
# within the 2 % band or not distinguishable from it (engine/tools/step_convergence.py). A default
# change that moves the answers fails here. Then the tool's teeth: a 5 ms step at 200 Hz control
# must fail the band, a 10 ms step at 100 Hz (where the muscle loop of the light joints diverges)
# is a failed run, exit 2, and so is a bad argument.
source "$(dirname "$0")/lib/preamble.bash" "$@"

tool=engine/tools/step_convergence.py
python3 "$tool" --cli "$exe" --duration 6s --members 8 --table "$tmp/default.md" --json "$tmp/default.json" --check \
  || { cat "$tmp/default.md" >&2 || true; fail "the default step is outside the 2 % band of the 0.25 ms reference"; }
python3 - "$tmp/default.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
assert r["reference"] == "0.25ms @ 1kHz" and r["members"] == 8 and r["band_percent"] == 2, r
[step] = r["steps"]
assert step["step"] == "default" and step["passes"], step
names = [row["metric"] for row in step["rows"]]
assert names == ["speed", "bounce p-p", "roll range", "pitch range", "mean joint error", "mean foot error", "air"], names
for row in step["rows"]:
    assert abs(row["diff"]) <= 0.02 + (0 if row["resolved"] else 2 * row["se"]), row
# The air used is resolved to the band at this length: it must be inside it.
air = step["rows"][-1]
assert air["resolved"] and abs(air["diff"]) <= 0.02, air
PY
grep -q "| default | mean joint error \[deg\] |" "$tmp/default.md" || fail "no table row for the default step"

set +e
python3 "$tool" --cli "$exe" --duration 6s --members 3 --step 5ms@200Hz --json "$tmp/coarse.json" --table "$tmp/coarse.md" --check
rc=$?
set -e
[ "$rc" = 1 ] || { cat "$tmp/coarse.md" >&2 || true; fail "a 5 ms step at 200 Hz passed the band (exit $rc)"; }
grep -q "| 5ms @ 200Hz | mean joint error \[deg\] | .* | NO |" "$tmp/coarse.md" || fail "the 5 ms step's joint error is not the failing row"

set +e
python3 "$tool" --cli "$exe" --duration 3s --members 2 --step 10ms@100Hz --table "$tmp/diverged.md" >"$tmp/diverged.out" 2>&1
rc=$?
set -e
[ "$rc" = 2 ] || fail "a diverging 10 ms step exited $rc, not 2"
grep -q "a run failed: .*physics_step=10ms" "$tmp/diverged.out" || fail "the failed run is not named: $(cat "$tmp/diverged.out")"
grep -q "the simulation diverged" "$tmp/diverged.out" || fail "the run's fault is not passed on"

set +e
python3 "$tool" --cli "$exe" --step 1ms >"$tmp/bad.out" 2>&1
rc=$?
set -e
[ "$rc" = 2 ] || fail "a step without a rate exited $rc, not 2"
grep -q "expected STEP@RATE" "$tmp/bad.out" || fail "the bad step's message does not say what is expected"
echo "step convergence: ok"
