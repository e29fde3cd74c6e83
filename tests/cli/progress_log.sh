#!/usr/bin/env bash
# Progress: with stderr in a log (not a terminal) a run prints a plain line every
# --progress-every seconds with done/total, elapsed time and ETA, and a closing line; on a
# terminal (script(1) gives one) a bar redrawn in place with the same counts; --quiet, nothing.
source "$(dirname "$0")/lib/preamble.bash" "$@"
run=(run scenarios/air_walking_tripod.yaml --set walking.duration=8s --set walking.settle=1s --set 'render.at=[]')

"$exe" "${run[@]}" --out "$tmp/log" --progress-every 0.05 >"$tmp/out.txt" 2>"$tmp/err.txt"
grep -Eq '^progress: walking: [0-9]+/8000 ms simulated \([0-9.]+ %\), [0-9.]+ s elapsed, ETA [0-9.]+ s$' "$tmp/err.txt" \
  || fail "no progress line with done/total, elapsed and ETA in the log: $(cat "$tmp/err.txt")"
tail -n 1 "$tmp/err.txt" | grep -Eq '^progress: walking: finished at 8000/8000 ms simulated \(100.0 %\), [0-9.]+ s elapsed$' \
  || fail "the log does not end with the closing line at 100 %: $(tail -n 3 "$tmp/err.txt")"
if grep -q $'\r' "$tmp/err.txt"; then fail "a log must not get carriage returns"; fi

"$exe" "${run[@]}" --out "$tmp/quiet" --quiet --progress-every 0.05 2>"$tmp/quiet.txt"
if grep -q '^progress:' "$tmp/quiet.txt"; then fail "--quiet printed progress"; fi

if command -v script >/dev/null; then
  # stdin from /dev/null: script copies it to the terminal it makes, so nothing waits on the test's input
  script -qec "$(printf '%q ' "$exe" "${run[@]}" --out "$tmp/tty")" /dev/null </dev/null >"$tmp/tty.txt"
  grep -q $'\r''walking  *\[#*\.*\] [0-9]*/8000 ms simulated' "$tmp/tty.txt" || fail "no bar on a terminal: $(tail -c 400 "$tmp/tty.txt" | od -c | tail -5)"
  grep -q '8000/8000 ms simulated (100.0 %)' "$tmp/tty.txt" || fail "the bar does not end at 100 %"
fi
echo "progress_log: all checks passed"
