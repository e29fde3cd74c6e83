#!/usr/bin/env bash
# The lab's bring-up tools against the board emulator (the interactive ones through a
# pseudo-terminal, answered from the emulator's --truth file: the protractor and the reference
# gauge): hw check passes a clean board and flags a channel the emulator makes implausible;
# hw monitor shows a changed reading within one refresh; hw valves drives exactly the valves it
# names, one at a time, never an inlet and an outlet of one muscle together, and records the
# answers; hw calibrate recovers known b and m and a known pressure offset from noisy readings,
# refits its pairs file to the same answer and refuses a poor fit; the air ramps never step a
# line's demand by more than their slope and bring the lines to the start pose's precharge.
source "$(dirname "$0")/lib/preamble.bash" "$@"
source "$(dirname "$0")/lib/board.bash"
trap 'kill "${board_pid:-0}" 2>/dev/null || true; rm -rf "$tmp"' EXIT
scenario=scenarios/hardware_air_walking.yaml
"$exe" hw keygen "$tmp/board.key" > /dev/null
# Normal scheduling, and watchdogs that ride out a loaded machine (a sanitizer build beside other tests).
common=(--set hardware.realtime.fifo=false --set hardware.realtime.lock_memory=false --set "hardware.transport.key_file=$tmp/board.key"
        --set hardware.transport.udp.port=47410 --set hardware.transport.udp.local_port=47411 --set hardware.safety.watchdog=0.3s
        --set hardware.emulator.board_watchdog=0.5s)
export OPERATOR_LIB="$root/tests/cli/lib"

# --- a clean board: check, the air ramps, the valve test
start_board "$scenario" "${common[@]}" --summary "$tmp/clean.json"
"$exe" hw check "$scenario" "${common[@]}" > "$tmp/check_clean.out" || fail "hw check of a clean board: exit $?: $(cat "$tmp/check_clean.out")"
grep -q "every channel plausible" "$tmp/check_clean.out" || fail "hw check: $(cat "$tmp/check_clean.out")"
[ "$(grep -c '^[RL][FMR]\.[a-z]* ' "$tmp/check_clean.out")" = 24 ] || fail "hw check does not list the 24 joints: $(cat "$tmp/check_clean.out")"

"$exe" run "$scenario" "${common[@]}" --set walking.duration=1.5s --set walking.settle=0.5s --set "render.at=[1 s]" --set hardware.pressurisation.up=0.5s \
  --set hardware.pressurisation.down=0.5s --set hardware.pressurisation.max_rate=600kPa/s --out "$tmp/ramp" --quiet > "$tmp/ramp.out" 2>&1 \
  || fail "the run with air ramps exited $?: $(cat "$tmp/ramp.out")"
python3 - "$tmp/ramp" <<'PY' || fail "air ramps"
import csv, json, sys
d = sys.argv[1]
m = json.load(open(f"{d}/manifest.json"))
assert m["status"] == "complete", m["status"]
p = json.load(open(f"{d}/walking_metrics.json"))["hardware"]["pressurisation"]
rows = list(csv.DictReader(open(f"{d}/pressurisation.csv")))
dt = 0.01  # rows at the log rate, 100 Hz
for phase, length in (("up", 0.5), ("down", 0.5)):
    r = [x for x in rows if x["phase"] == phase]
    assert r and p[phase]["status"] == "completed", (phase, p[phase])
    lines = [k[:-len(".demand_kPa")] for k in r[0] if k.endswith(".demand_kPa")]
    assert len(lines) == 48, len(lines)
    # Every line's demand is a straight line from where it read to its target, no steeper than
    # its span over the ramp time and never beyond the rate limit (600 kPa/s): between two rows
    # no line's demand moves by more than that slope allows.
    worst = 0
    for l in lines:
        d_ = [float(x[l + ".demand_kPa"]) for x in r]
        span = abs(d_[-1] - d_[0])
        slope = min(span / length, 600.0)
        for a, b in zip(d_, d_[1:]):
            step = abs(b - a)
            worst = max(worst, step / (slope * dt) if slope > 0 else 0)
            assert step <= slope * dt * 1.0001 + 0.011, (phase, l, a, b, slope)
    assert p[phase]["largest_demand_step_kPa"] <= 600.0 * 0.001 * 1.0001, p[phase]
    last = r[-1]
    if phase == "up":
        # The lines reached the start pose's precharge (the inverse statics): well above the atmosphere.
        reached = [abs(float(last[l + ".p_kPa"]) - float(last[l + ".demand_kPa"])) for l in lines]
        assert max(float(last[l + ".demand_kPa"]) for l in lines) > 100, "no precharge"
        assert max(reached) <= 20.0 + 0.5, (max(reached), p[phase])
    else:
        assert max(abs(float(last[l + ".p_kPa"])) for l in lines) <= 20.5, "not vented"
print("air ramps: largest demand step", p["up"]["largest_demand_step_kPa"], "kPa per period up,", p["down"]["largest_demand_step_kPa"], "down; worst final error up",
      p["up"]["worst_final_error_kPa"], "kPa")
PY

# hw valves refuses a stdin that is not a terminal unless told, before it opens the board.
set +e; "$exe" hw valves "$scenario" "${common[@]}" -o "$tmp/valves_none.csv" < /dev/null > "$tmp/valves_none.out" 2>&1; rc=$?; set -e
[ "$rc" = 2 ] && grep -q "not a terminal" "$tmp/valves_none.out" || fail "hw valves without a terminal: exit $rc: $(cat "$tmp/valves_none.out")"
python3 - "$exe" "$scenario" "$tmp" "${common[@]}" <<'PY' || fail "hw valves"
import csv, os, sys
sys.path.insert(0, os.environ["OPERATOR_LIB"])
from lab_operator import drive
exe, scenario, tmp, common = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4:]
# The operator confirms every valve but RF.cf's flexor outlet, where they saw nothing.
answers = lambda m: "n" if "RF.cf.flexor.outlet" in m.group(0) else "y"
rc, out = drive([exe, "hw", "valves", scenario, *common, "-o", f"{tmp}/valves.csv", "--only", "RF.cf", "--only", "LM.beta.extensor.inlet"],
                [(r"\[\d+/\d+\] (\S+) \(board output \d+\): pulse\n.*\n.*instead: ", answers)])
assert rc == 1, (rc, out)  # one valve not confirmed
rows = list(csv.DictReader(open(f"{tmp}/valves.csv")))
got = {r["valve"]: r for r in rows}
assert list(got) == ["RF.cf.flexor.inlet", "RF.cf.flexor.outlet", "RF.cf.extensor.inlet", "RF.cf.extensor.outlet", "LM.beta.extensor.inlet"], list(got)
assert got["RF.cf.flexor.outlet"]["answer"] == "nothing moved" and got["RF.cf.flexor.inlet"]["answer"] == "confirmed", rows
# What the sensors saw: an inlet pulse raises its own line, an outlet pulse lowers it.
for v, r in got.items():
    dp = float(r["line_change_psi"])
    assert (dp > 1.0) if v.endswith("inlet") else (dp < -1.0), (v, r)
print("hw valves:", {v: r["line_change_psi"] for v, r in got.items()})
PY
stop_board
python3 - "$tmp/clean.json" "$tmp/valves.csv" <<'PY' || fail "the valve test drove other valves than it named"
import csv, json, sys
s = json.load(open(sys.argv[1]))
named = {r["output"] for r in csv.DictReader(open(sys.argv[2]))}
# The board's last session was the valve test: it opened exactly the outputs it pulsed. Over
# every session on this board (the check, the run with its ramps, the valve test) no muscle had
# its inlet and outlet open in one frame.
assert set(s["opened_outputs"]) == named, (s["opened_outputs"], named)
assert s["muscle_frames_with_inlet_and_outlet_open"] == 0, s["muscle_frames_with_inlet_and_outlet_open"]
PY

# --- a sensor that fails mid-watch: RF.beta's side a reads 0 from 0.6 s on
start_board "$scenario" "${common[@]}" --fault stuck@0.6:RF.beta.angle.a=0
"$exe" hw monitor "$scenario" "${common[@]}" --refresh 0.2 --seconds 1.6 > "$tmp/monitor.out" || fail "hw monitor exited $?: $(tail "$tmp/monitor.out")"
python3 - "$tmp/monitor.out" <<'PY' || fail "hw monitor: $(head -30 "$tmp/monitor.out")"
import re, sys
frames = re.split(r"(?m)^(?=hw monitor t=)", open(sys.argv[1]).read())
seen = []
for f in frames:
    m = re.match(r"hw monitor t=([0-9.]+) s", f)
    row = re.search(r"(?m)^RF\.beta +\S*?\(\s*([0-9.]+)\)(.*)$", f)
    if m and row:
        seen.append((float(m.group(1)), float(row.group(1)), row.group(2)))
assert len(seen) >= 7, seen
refresh, at = 0.2, 0.6
before = [s for s in seen if s[0] < at - 0.1]
after = [s for s in seen if s[0] >= at + refresh + 0.1]
assert before and all(s[1] > 0 for s in before), before
# Within one refresh of the change, every frame shows it, flagged once it has lasted 50 ms.
assert after and all(s[1] == 0 and "a:saturated" in s[2] for s in after), after
print("hw monitor:", [(t, c) for t, c, _ in seen])
PY
set +e; "$exe" hw check "$scenario" "${common[@]}" --seconds 0.5 > "$tmp/check_stuck.out" 2>&1; rc=$?; set -e
[ "$rc" = 1 ] || fail "hw check of a stuck channel: exit $rc: $(cat "$tmp/check_stuck.out")"
grep -q "[0-9] implausible" "$tmp/check_stuck.out" && grep -q "RF.beta.angle.a (input [0-9]*) saturated" "$tmp/check_stuck.out" \
  || fail "hw check does not name the stuck channel: $(cat "$tmp/check_stuck.out")"
stop_board

# --- calibration: the emulated robot's sensors read a table with known b and m for RF.cf and
# RF.ft and pressure lines with known offsets, with noise; the tools read with the shipped files.
python3 - "$tmp" <<'PY'
import sys
tmp = sys.argv[1]
rows = open("hardware/robot5_joint_calibration.csv").read().splitlines()
known = {"RF.cf": (100.0, 2.5), "RF.ft": (128.0, -2.0)}
out = []
for l in rows:
    c = l.split(",")
    if len(c) > 3 and c[2] in known:
        c[3], c[4], c[5] = "%.4f" % known[c[2]][0], "%.4f" % known[c[2]][1], "engine"
        l = ",".join(c[:6]) + ",known"
    out.append(l)
open(f"{tmp}/joints_true.csv", "w").write("\n".join(out) + "\n")
lines = {"RF.cf.flexor": (0.36, -9.5), "RF.cf.extensor": (0.38, -5.0)}
out = []
for l in open("hardware/robot5/pressure_calibration.csv").read().splitlines():
    name = l.split(",")[0]
    out.append(f"{name},{lines[name][0]},{lines[name][1]}" if name in lines else l)
open(f"{tmp}/pressure_true.csv", "w").write("\n".join(out) + "\n")
PY
start_board "$scenario" "${common[@]}" --set "robot.sensors.calibration=$tmp/joints_true.csv" --set "hardware.pressure_calibration=$tmp/pressure_true.csv" \
  --set dynamics.sensors.angle_noise=0.5deg --set dynamics.sensors.pressure_noise=0.3psi --truth "$tmp/truth.csv"
python3 - "$exe" "$scenario" "$tmp" "${common[@]}" <<'PY' || fail "hw calibrate"
import csv, os, sys
sys.path.insert(0, os.environ["OPERATOR_LIB"])
from lab_operator import drive, truth
exe, scenario, tmp, common = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4:]
gauge = lambda m: "%.1f" % truth(f"{tmp}/truth.csv")[m.group(1)]  # a protractor to 0.1 deg, a gauge to 0.1 psi
rc, out = drive([exe, "hw", "calibrate", "angles", scenario, *common, "-o", f"{tmp}/angles.csv", "--only", "RF.cf", "--only", "RF.ft", "--settle", "0.5"],
                [(r"(\S+) at its [a-z ]+ reads .*measured angle \[deg\]: ", gauge)])
assert rc == 0, (rc, out)
fit = {r["joint"]: r for r in csv.DictReader(l for l in open(f"{tmp}/angles.csv") if not l.startswith("#"))}
for joint, (b, m) in {"RF.cf": (100.0, 2.5), "RF.ft": (128.0, -2.0)}.items():
    got_b, got_m = float(fit[joint]["b"]), float(fit[joint]["m"])
    assert abs(got_m - m) <= 0.03 * abs(m) and abs(got_b - b) <= 2.0, (joint, got_b, got_m, out)
    print(f"hw calibrate angles {joint}: b {got_b:.2f} (true {b}), m {got_m:.4f} (true {m})")
assert fit["LF.gamma"]["b"] == "176.9188" and fit["LF.gamma"]["convention"] == "appendix", fit["LF.gamma"]  # the others kept
rc, out = drive([exe, "hw", "calibrate", "pressures", scenario, *common, "-o", f"{tmp}/pressures.csv", "--only", "RF.cf", "--settle", "0.5", "--levels", "30,60"],
                [(r"(\S+) held near .* reference gauge \[psi\]: ", gauge)])
assert rc == 0, (rc, out)
fit = {r["line"]: r for r in csv.DictReader(l for l in open(f"{tmp}/pressures.csv") if not l.startswith("#"))}
for line, (m, b) in {"RF.cf.flexor": (0.36, -9.5), "RF.cf.extensor": (0.38, -5.0)}.items():
    got_m, got_b = float(fit[line]["m"]), float(fit[line]["b"])
    assert abs(got_m - m) <= 0.02 * m and abs(got_b - b) <= 0.6, (line, got_m, got_b, out)
    print(f"hw calibrate pressures {line}: offset b {got_b:.2f} psi (true {b}), m {got_m:.4f} (true {m})")
assert float(fit["LF.cf.flexor"]["m"]) == 0.3712, fit["LF.cf.flexor"]
PY
stop_board

# --from: the pairs a session wrote fit again to the same file; a poor pair is refused, nothing written.
"$exe" hw calibrate angles "$scenario" "${common[@]}" --from "$tmp/angles.pairs.csv" -o "$tmp/angles_again.csv" > /dev/null || fail "refit from the pairs"
diff <(grep -v '^#' "$tmp/angles.csv") <(grep -v '^#' "$tmp/angles_again.csv") || fail "the refit differs"
{ cat "$tmp/angles.pairs.csv"; echo "RF.cf,160.0,40.0"; } > "$tmp/poor.csv"
set +e; "$exe" hw calibrate angles "$scenario" --from "$tmp/poor.csv" -o "$tmp/angles_poor.csv" > "$tmp/poor.out" 2>&1; rc=$?; set -e
[ "$rc" = 1 ] && [ ! -e "$tmp/angles_poor.csv" ] && grep -q "RF.cf .*beyond the bound" "$tmp/poor.out" \
  || fail "a poor fit: exit $rc, $(cat "$tmp/poor.out")"
printf 'channel,reading,value\nRF.cf,12x,3\n' > "$tmp/bad.csv"
set +e; "$exe" hw calibrate angles "$scenario" --from "$tmp/bad.csv" -o "$tmp/angles_bad.csv" > "$tmp/bad.out" 2>&1; rc=$?; set -e
[ "$rc" = 2 ] && grep -q "bad.csv:2:7" "$tmp/bad.out" || fail "a malformed pairs file: exit $rc, $(cat "$tmp/bad.out")"
echo "hardware tools: all checks passed"
