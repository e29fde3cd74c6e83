#!/usr/bin/env bash
# A puppet file end to end, the seed's way onto the robot (8.4.1): a Bullet air walk (3 s) is
# recorded as a puppet file; the file is what `puppet plan` makes offline from the same scenario
# (the tripod's targets do not depend on the plant); it plays back on the hardware backend through
# the board emulator (udp), where the joints follow it with a mean |joint error| within 20 % of
# the original run's, against the file's own targets.
source "$(dirname "$0")/lib/preamble.bash" "$@"
source "$(dirname "$0")/lib/board.bash"
trap 'kill "${board_pid:-0}" 2>/dev/null || true; rm -rf "$tmp"' EXIT
# Two tripod cycles after a 0.6 s settle; no snapshots.
short=(--set walking.duration=3s --set walking.settle=0.6s --set render=null)
"$exe" run scenarios/air_walking_tripod.yaml "${short[@]}" --out "$tmp/sim" --quiet || fail "the Bullet run exited $?"
"$exe" puppet record "$tmp/sim" -o "$tmp/walk.puppet.csv" > "$tmp/out" || fail "record: $(cat "$tmp/out")"
grep -q "300 rows at 100 Hz" "$tmp/out" || fail "record: $(cat "$tmp/out")"
grep -q "^# source: recorded from $tmp/sim (scenario air_walking_tripod, backend bullet)" "$tmp/walk.puppet.csv" || fail "source: $(grep source "$tmp/walk.puppet.csv")"
"$exe" puppet plan scenarios/air_walking_tripod.yaml -o "$tmp/plan.puppet.csv" --duration 3 > /dev/null || fail "plan"
python3 - "$tmp/walk.puppet.csv" "$tmp/plan.puppet.csv" <<'PY' || fail "the recorded and the planned file differ"
import sys
def rows(f):
    return [l.split(",") for l in open(f).read().split("\n") if l and not l.startswith("#")]
a, b = rows(sys.argv[1]), rows(sys.argv[2])
# The run logs rows before its end (0 .. 2.99 s), the plan up to it (0 .. 3 s).
assert a[0] == b[0] and len(a) == 301 and len(b) == 302, (a[0][:3], len(a), len(b))
worst = max(abs(float(x) - float(y)) for ra, rb in zip(a[1:], b[1:301]) for x, y in zip(ra, rb))
assert worst < 2e-4, worst  # the files' four decimals
PY

"$exe" hw keygen "$tmp/board.key" > /dev/null
common=(--set hardware.realtime.fifo=false --set hardware.realtime.lock_memory=false --set "hardware.transport.key_file=$tmp/board.key"
        --set hardware.transport.udp.port=47310 --set hardware.transport.udp.local_port=47311 "${short[@]}" --set "walking.puppet.file=$tmp/walk.puppet.csv")
start_board scenarios/hardware_air_walking.yaml "${common[@]}"
"$exe" run scenarios/hardware_air_walking.yaml "${common[@]}" --out "$tmp/hw" --quiet || fail "the hardware playback exited $?: $(cat "$tmp/board.log")"
stop_board

sim=$(mean_joint_error "$tmp/sim")
hw=$(mean_joint_error "$tmp/hw")
echo "mean |joint error| after settle: Bullet run $sim deg, its puppet file played on the hardware backend $hw deg"
python3 - "$tmp/hw" "$tmp/walk.puppet.csv" "$sim" "$hw" <<'PY' || fail "the hardware playback"
import csv, json, math, sys
d, puppet, sim, hw = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4])
assert abs(hw - sim) <= 0.2 * sim, (hw, sim)
m = json.load(open(f"{d}/manifest.json"))
assert m["status"] == "complete", m["status"]
w = json.load(open(f"{d}/walking_metrics.json"))
assert w["run"]["backend"] == "hardware" and w["run"]["puppet"]["rows"] == 300, w["run"]
assert w["hardware"]["link"]["dropped"] == 0, w["hardware"]["link"]
# The joint errors are against the file: the logged targets are its rows.
rows = [l.split(",") for l in open(puppet).read().split("\n") if l and not l.startswith("#")]
col = rows[0].index("RF.cf")
log = [{k.split(" [")[0]: v for k, v in r.items()} for r in csv.DictReader(open(f"{d}/signals.csv"))]
assert len(log) == 300, len(log)
for k in (0, 77, 299):
    assert abs(math.degrees(float(log[k]["joint.RF.cf.q_des"])) - float(rows[1 + k][col])) < 1e-3, k
assert "puppet file" in open(f"{d}/report.md").read()
PY
