# Sourced by the hardware tests after preamble.bash: start_board ARGS... runs blaberus-board (next
# to the blaberus binary) in the background with its output in $tmp/board.log, waits until it
# says it is ready, and leaves its pid in $board_pid; stop_board sends SIGTERM and waits.
board="$(dirname "$exe")/blaberus-board"
[ -x "$board" ] || fail "no blaberus-board next to $exe"
start_board() {
  : > "$tmp/board.log"
  "$board" "$@" > "$tmp/board.log" 2>&1 &
  board_pid=$!
  for _ in $(seq 1 600); do
    grep -q "^blaberus-board: ready" "$tmp/board.log" && return 0
    kill -0 "$board_pid" 2>/dev/null || fail "blaberus-board exited before it was ready: $(cat "$tmp/board.log")"
    sleep 0.1
  done
  fail "blaberus-board was not ready within 60 s: $(cat "$tmp/board.log")"
}
stop_board() {
  kill -TERM "$board_pid" 2>/dev/null || true
  wait "$board_pid" 2>/dev/null || true
}
# The mean over the joints of the mean |joint error| after settle, from a run folder.
mean_joint_error() {
  python3 -c "import json,sys; j=json.load(open(sys.argv[1]+'/walking_metrics.json'))['joints']; v=[x['mean_abs_deg'] for x in j.values() if 'mean_abs_deg' in x]; print(sum(v)/len(v))" "$1"
}
