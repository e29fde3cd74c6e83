#!/usr/bin/env bash
# Faults injected by the board emulator into air walking on backend hardware. Isolated drops,
# corrupt, reordered and replayed frames are counted and the run completes; a burst of losses
# beyond the watchdog, a long delay, a silent board, the emulator dying or killed, a sensor stuck
# at 0 or 255 and the board's emergency stop each end the run in the safe state soon after the
# fault, with a message naming it and the log complete up to it; SIGINT does the same.
source "$(dirname "$0")/lib/preamble.bash" "$@"
source "$(dirname "$0")/lib/board.bash"
trap 'kill "${board_pid:-0}" 2>/dev/null || true; rm -rf "$tmp"' EXIT
scenario=scenarios/hardware_air_walking.yaml
"$exe" hw keygen "$tmp/board.key" > /dev/null
# Normal scheduling in tests: a SCHED_FIFO loop that overran on a loaded machine (a sanitizer
# build beside other tests) would starve the emulator it waits for.
common=(--set hardware.pressurisation.ramp=false --set hardware.realtime.fifo=false --set hardware.realtime.lock_memory=false --set "hardware.transport.key_file=$tmp/board.key" --set hardware.transport.udp.port=47210
        --set hardware.transport.udp.local_port=47211 --set walking.duration=2.5s --set walking.settle=0.5s)

# run NAME [FAULT...]: the board with those faults, then the run; leaves the run's exit code in $rc.
run() {
  local name=$1; shift
  local faults=()
  for f in "$@"; do faults+=(--fault "$f"); done
  start_board "$scenario" "${common[@]}" "${faults[@]}" --summary "$tmp/$name.board.json"
  set +e; "$exe" run "$scenario" "${common[@]}" --out "$tmp/$name" --quiet > "$tmp/$name.out" 2>&1; rc=$?; set -e
  stop_board
}

# expect_safe NAME WORDS AT [LATEST]: the run failed (exit 1) at a fault whose message contains
# WORDS, no earlier than AT (less 0.1 s: the two sides' clocks) and no later than LATEST (default: the 50 ms watchdog and 150 ms of
# slack after AT), in the safe state, with every signal row up to the fault written.
expect_safe() {
  [ "$rc" = 1 ] || fail "$1: exit $rc, expected 1: $(cat "$tmp/$1.out")"
  python3 - "$tmp/$1" "$2" "$3" "${4:-$(python3 -c "print($3 + 0.2)")}" <<'PY' || fail "$1: $(cat "$tmp/$1.out")"
import csv, json, sys
d, words, at, latest = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4])
m = json.load(open(f"{d}/manifest.json"))
assert m["status"] == "failed", m["status"]
f = m["faults"][0]
assert words in f["message"], f["message"]
# The run's plant time counts loop cycles (a skipped deadline is not counted) and the emulator
# times its faults by the wall clock from the first command it saw: allow them 0.1 s apart.
assert at - 0.1 <= f["t"] <= latest, f
assert m["signals"]["rows_dropped"] == 0, m["signals"]
t = [float(r[0]) for r in list(csv.reader(open(f"{d}/signals.csv")))[1:]]
assert t[-1] >= f["t"] - 0.011, (t[-1], f["t"])  # logged at 100 Hz up to the fault
events = [json.loads(l) for l in open(f"{d}/events.jsonl")]
assert any(e.get("event") == "fault" or e.get("kind") == "fault" for e in events), events[:3]
PY
}

run isolated drop@0.5:2 corrupt@0.8:3 reorder@1.0 replay@1.2:5
[ "$rc" = 0 ] || fail "isolated faults: exit $rc: $(cat "$tmp/isolated.out")"
python3 - "$tmp/isolated" <<'PY' || fail "isolated faults"
import json, sys
m = json.load(open(sys.argv[1] + "/manifest.json"))
assert m["status"] == "complete", m["status"]
h = json.load(open(sys.argv[1] + "/walking_metrics.json"))["hardware"]
assert h["link"]["bad_crc"] == 3, h["link"]
assert h["link"]["replayed"] >= 6, h["link"]  # five replays and the overtaken frame of the swapped pair
assert h["sequence_gaps"] >= 5, h  # at least the two never sent and the three corrupted
PY

run burst drop@0.8:200
expect_safe burst "watchdog: no valid sensor frame" 0.8
python3 - "$tmp/burst.board.json" <<'PY' || fail "the board did not receive the safe state"
import json, sys
b = json.load(open(sys.argv[1]))
assert b["estop"], b
PY
run delay delay@0.8:0.3
expect_safe delay "watchdog" 0.8
run silent silence@0.8
expect_safe silent "watchdog" 0.8
run died exit@0.8
expect_safe died "watchdog" 0.8
run stuck0 stuck@0.8:RF.beta.angle.a=0
expect_safe stuck0 "RF.beta.angle.a" 0.8
run stuck255 stuck@0.8:LM.cf.angle.b=255
expect_safe stuck255 "LM.cf.angle.b" 0.8
run estop estop@0.8
expect_safe estop "emergency stop" 0.8

# The emulator killed (SIGKILL, no goodbye) part-way through the run.
start_board "$scenario" "${common[@]}"
"$exe" run "$scenario" "${common[@]}" --out "$tmp/killed" --quiet > "$tmp/killed.out" 2>&1 &
run_pid=$!
for _ in $(seq 1 600); do [ -f "$tmp/killed/signals.csv.partial" ] && break; sleep 0.01; done
sleep 0.8
kill -KILL "$board_pid"
set +e; wait "$run_pid"; rc=$?; set -e
expect_safe killed "watchdog" 0.3 2.4

# SIGINT to the controller: interrupted, the board gets the safe state.
start_board "$scenario" "${common[@]}" --summary "$tmp/sigint.board.json"
"$exe" run "$scenario" "${common[@]}" --out "$tmp/sigint" --quiet > "$tmp/sigint.out" 2>&1 &
run_pid=$!
for _ in $(seq 1 600); do [ -f "$tmp/sigint/signals.csv.partial" ] && break; sleep 0.01; done
sleep 0.8
kill -INT "$run_pid"
set +e; wait "$run_pid"; rc=$?; set -e
stop_board
[ "$rc" != 0 ] || fail "an interrupted hardware run exited 0"
python3 - "$tmp/sigint" "$tmp/sigint.board.json" <<'PY' || fail "SIGINT"
import json, sys
assert json.load(open(sys.argv[1] + "/manifest.json"))["status"] == "interrupted"
assert json.load(open(sys.argv[2]))["estop"]
PY
