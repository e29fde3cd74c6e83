#!/usr/bin/env bash
# SIGTERM (what Slurm, CI and `timeout` send) stops a run like Ctrl-C: the manifest says
# interrupted, every file is closed (no .partial left), the report is written, the exit code is
# not 0.
source "$(dirname "$0")/lib/preamble.bash" "$@"
"$exe" run scenarios/ground_walking_tripod.yaml --set walking.duration=600s --set 'render.at=[]' --out "$tmp/run" --quiet \
  2>"$tmp/stderr" &
pid=$!
# Wait until the run is under way (its signal file exists), then stop it.
for _ in $(seq 1 600); do [ -e "$tmp/run/signals.csv.partial" ] && break; sleep 0.1; done
[ -e "$tmp/run/signals.csv.partial" ] || fail "the run never started: $(cat "$tmp/stderr")"
sleep 1
kill -TERM "$pid"
set +e; wait "$pid"; rc=$?; set -e
[ "$rc" -ne 0 ] || fail "an interrupted run exited 0"
python3 - "$tmp/run" <<'PY' || fail "manifest: $(cat "$tmp/run/manifest.json" | head -c 400)"
import json, sys
m = json.load(open(sys.argv[1] + "/manifest.json"))
assert m["status"] == "interrupted", m["status"]
assert m["end_time"], m
PY
partial=$(find "$tmp/run" -name '*.partial')
[ -z "$partial" ] || fail "files left unfinished: $partial"
[ -s "$tmp/run/report.md" ] || fail "no report"
[ -s "$tmp/run/signals.csv" ] || fail "no signals"
grep -q "interrupted" "$tmp/stderr" || fail "stderr does not say it was interrupted: $(cat "$tmp/stderr")"
echo "sigterm: stopped, closed and marked interrupted (exit $rc)"
