#!/usr/bin/env bash
# Hardware in the loop: the air-walking scenario on backend hardware, end to end through the board
# emulator over udp and over a serial pseudo-terminal, against the same scenario on the Bullet
# plant directly (the same sensor model on both sides): the mean |joint error| after the settle
# time agrees within 20 % over 5 s (2.6 s after settle). A dry run sends only closed valves.
source "$(dirname "$0")/lib/preamble.bash" "$@"
source "$(dirname "$0")/lib/board.bash"
trap 'kill "${board_pid:-0}" 2>/dev/null || true; rm -rf "$tmp"' EXIT
scenario=scenarios/hardware_air_walking.yaml
"$exe" hw keygen "$tmp/board.key" > /dev/null
[ "$(stat -c %a "$tmp/board.key")" = 600 ] || fail "the key file is not mode 600"
set +e; "$exe" hw keygen "$tmp/board.key" > "$tmp/out" 2>&1; rc=$?; set -e
[ "$rc" = 2 ] && grep -q "exists" "$tmp/out" || fail "keygen over an existing key: exit $rc, $(cat "$tmp/out")"
# Normal scheduling in tests: a SCHED_FIFO loop that overran on a loaded machine (a sanitizer
# build beside other tests) would starve the emulator it waits for.
common=(--set hardware.pressurisation.ramp=false --set hardware.realtime.fifo=false --set hardware.realtime.lock_memory=false --set "hardware.transport.key_file=$tmp/board.key" --set hardware.transport.udp.port=47110
        --set hardware.transport.udp.local_port=47111 --set walking.duration=5s)

start_board "$scenario" "${common[@]}" --summary "$tmp/board_udp.json"
"$exe" run "$scenario" "${common[@]}" --out "$tmp/udp" --quiet || fail "the udp run exited $?: $(cat "$tmp/board.log")"
stop_board

start_board "$scenario" "${common[@]}" --transport serial --pty "$tmp/board.tty" --summary "$tmp/board_serial.json"
"$exe" run "$scenario" "${common[@]}" --set hardware.transport.kind=serial --set "hardware.transport.serial.device=$tmp/board.tty" \
  --out "$tmp/serial" --quiet || fail "the serial run exited $?: $(cat "$tmp/board.log")"
stop_board

start_board "$scenario" "${common[@]}" --summary "$tmp/board_dry.json"
"$exe" run "$scenario" "${common[@]}" --set walking.duration=2.5s --set walking.settle=0.5s --dry-run --out "$tmp/dry" --quiet \
  || fail "the dry run exited $?"
stop_board

"$exe" run scenarios/air_walking_tripod.yaml --set walking.duration=5s --out "$tmp/sim" --quiet || fail "the Bullet run exited $?"

sim=$(mean_joint_error "$tmp/sim")
for t in udp serial; do
  hw=$(mean_joint_error "$tmp/$t")
  echo "mean |joint error| after settle: bullet $sim deg, hardware over $t $hw deg"
  python3 - "$tmp/$t" "$sim" "$hw" "$tmp/board_$t.json" <<'PY' || fail "hardware over $t"
import json, sys
d, sim, hw, board = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), json.load(open(sys.argv[4]))
assert abs(hw - sim) <= 0.2 * sim, (hw, sim)
m = json.load(open(f"{d}/manifest.json"))
assert m["status"] == "complete", m["status"]
assert m["signals"]["rows_dropped"] == 0 and m["signals"]["gaps"] == [], m["signals"]
w = json.load(open(f"{d}/walking_metrics.json"))
h = w["hardware"]
assert h["link"]["dropped"] == 0, h["link"]
assert h["loop"]["cycles"] == 5000, h["loop"]
for k in ("p50", "p99", "max"):
    assert h["loop"]["period_us"][k] > 0 and h["loop"]["jitter_us"][k] >= 0, h["loop"]
# The board saw every command and, at the end, the safe state's estop.
assert board["link"]["accepted"] >= 5003 and board["link"]["dropped"] == 0 and board["estop"], board
header = [c.split(" [")[0] for c in open(f"{d}/signals.csv").readline().strip().split(",")]
for s in ("hw.in.RF.gamma.angle.a.count", "hw.in.RF.gamma.angle.b.count", "hw.in.LR.ft.pressure.extensor.count", "joint.RF.gamma.q",
          "valve.RF.gamma.flexor.inlet.duty_sent", "joint.RF.gamma.sensors_disagree"):
    assert s in header, s
assert "joint.RF.gamma.velocity" not in header  # the robot measures no joint rates
report = open(f"{d}/report.md").read()
assert "control loop jitter p99" in report and "Robot V hardware" in report
PY
done
python3 - "$tmp/dry" "$tmp/board_dry.json" <<'PY' || fail "the dry run"
import json, sys
m = json.load(open(sys.argv[1] + "/manifest.json"))
assert m["status"] == "complete" and m["scenario"]["hardware"]["dry_run"] is True
board = json.load(open(sys.argv[2]))
assert board["link"]["accepted"] >= 2503 and board["max_duty_commanded"] == 0, board
import csv
rows = [{k.split(" [")[0]: v for k, v in r.items()} for r in csv.DictReader(open(sys.argv[1] + "/signals.csv"))]
assert max(float(r["valve.RF.cf.flexor.inlet.duty_sent"]) + float(r["valve.RF.cf.extensor.inlet.duty_sent"]) for r in rows) > 0  # what it would have sent
PY
