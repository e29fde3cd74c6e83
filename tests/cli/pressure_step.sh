#!/usr/bin/env bash
# The pressure_step task (one line's pressure loop on a blocked chamber) end to end, with the
# averaged valves as shipped and with the switching valves at 0.1 ms:
#   - the loop's 10-90 % rise is at most 1.5 times the full valve's and it overshoots by at most
#     10 %, up and down (the issue's bound), and the report says so;
#   - the bandwidth metrics are there and the amplitude ratio falls with frequency;
#   - signals.csv has every run's demand and pressure, the figures are drawn;
#   - an unknown line is refused with exit 2 naming pressure_step.line, before any run folder.
source "$(dirname "$0")/lib/preamble.bash" "$@"

check() {  # run folder, valve model
  python3 - "$1" "$2" <<'PY'
import csv, json, math, sys
d, valves = sys.argv[1], sys.argv[2]
assert json.load(open(f"{d}/manifest.json"))["status"] == "complete"
m = json.load(open(f"{d}/metrics.json"))
v = lambda k: m[k]["value"]
for w in ("step up", "step down"):
    ratio, over = v(f"{w}: rise ratio loop / full valve"), v(f"{w}: overshoot, loop")
    print(f"{valves} {w}: loop rise {v(f'{w}: rise time 10-90 %, loop'):.1f} ms, full valve {v(f'{w}: rise time 10-90 %, full valve'):.1f} ms, "
          f"ratio {ratio:.2f}, overshoot {over:.1f} %, final error {v(f'{w}: final error, loop'):.2f} kPa")
    assert ratio is not None and ratio <= 1.5, (w, ratio)
    assert over <= 10.0, (w, over)
    assert v(f"{w}: within the bound (rise ratio <= 1.5, overshoot <= 10 %)") == 1, w
    # Switching valves: the loop stops within half its smallest pulse (about 25 kPa on this line).
    assert abs(v(f"{w}: final error, loop")) < 15.0, (w, v(f"{w}: final error, loop"))
freqs = [1, 2, 5, 10, 20]
ratios = [v(f"amplitude ratio at {f} Hz") for f in freqs]
lags = [v(f"phase lag at {f} Hz") for f in freqs]
print(f"{valves} amplitude ratios {['%.3f' % r for r in ratios]}, phase lags {['%.1f' % l for l in lags]} deg")
assert all(r is not None and r > 0 for r in ratios), ratios
# Above its peak the ratio falls with frequency and ends below where it started. Averaged valves
# peak at the lowest frequency; switching valves track slow sines in steps of their smallest pulse,
# which clips the peaks, so their ratio rises to a peak first (about 5 Hz).
start = 0 if valves == "averaged" else ratios.index(max(ratios))
assert all(b <= a + 0.02 for a, b in zip(ratios[start:], ratios[start + 1:])), f"the amplitude ratio does not fall with frequency: {ratios}"
assert ratios[-1] < min(ratios[:-1]) and ratios[-1] < ratios[0] - 0.05, ratios
assert lags[-1] > lags[0], lags
bw = m["-3 dB frequency"]
assert bw["unit"] == "Hz"
assert (bw["value"] is not None and 1 < bw["value"] <= 20) or "above the highest frequency tried" in bw.get("why", ""), bw
print(f"{valves} -3 dB: {bw['value']} {bw.get('why', '')}")
assert v("runs that commanded the line's inlet and outlet together") == 0
header = next(csv.reader(open(f"{d}/signals.csv")))
for run in ("step_up_loop", "step_up_full_valve", "step_down_loop", "step_down_full_valve", "sine_1Hz", "sine_20Hz"):
    assert f"p_{run} [kPa gauge]" in header and f"demand_{run} [kPa gauge]" in header, run
report = open(f"{d}/report.md").read()
assert "figures/pressure_step_response.png" in report and "Rise ratio loop / full valve" in report
for f in ("pressure_step_response.png", "pressure_tracking_bode.png"):
    import os
    assert os.path.getsize(f"{d}/figures/{f}") > 0, f
PY
}

"$exe" run scenarios/pressure_step.yaml --out "$tmp/averaged" --quiet || fail "the averaged run exited $?"
check "$tmp/averaged" averaged || fail "pressure step, averaged valves"
"$exe" run scenarios/pressure_step.yaml --set pneumatics.valve_model=switching --set pneumatics.substep=0.1ms --out "$tmp/switching" --quiet \
  || fail "the switching run exited $?"
check "$tmp/switching" switching || fail "pressure step, switching valves"

set +e; "$exe" run scenarios/pressure_step.yaml --set pressure_step.line=RF.cf.flexer --out "$tmp/bad" > "$tmp/out" 2>&1; rc=$?; set -e
[ "$rc" = 2 ] && grep -q "pressure_step.line" "$tmp/out" && grep -q "RF.cf.flexer" "$tmp/out" || fail "unknown line: exit $rc, $(cat "$tmp/out")"
[ ! -e "$tmp/bad/manifest.json" ] || fail "a refused run left a run folder"
echo "pressure step: both valve models and the refusal checked"
