#!/usr/bin/env bash
# SIGTERM part-way through a study: the running variant is stopped and marked, the study says
# interrupted and exits non-zero; --resume then runs only what is missing (the finished variants'
# folders are not touched) and completes the summary.
source "$(dirname "$0")/lib/preamble.bash" "$@"
study=tests/data/studies/two_keys.yaml
"$exe" study run "$study" --out "$tmp/s" --jobs 1 --quiet 2>"$tmp/err" &
pid=$!
for _ in $(seq 1 1200); do [ "$(ls "$tmp"/s/logs/*.exit 2>/dev/null | wc -l)" -ge 2 ] && break; sleep 0.05; done
kill -TERM "$pid"
set +e; wait "$pid"; stopped_rc=$?; set -e
[ "$stopped_rc" -ne 0 ] || fail "an interrupted study exited 0"
python3 - "$tmp/s" "$tmp/before.json" <<'PY' || fail "after SIGTERM: $(cat "$tmp/err")"
import csv, json, sys
d = sys.argv[1]
assert json.load(open(f"{d}/manifest.json"))["status"] == "interrupted"
rows = list(csv.DictReader(open(f"{d}/summary.csv")))
done = [r["id"] for r in rows if r["status"] == "complete"]
assert 2 <= len(done) < 6, [r["status"] for r in rows]
starts = {i: json.load(open(f"{d}/variants/{i}/manifest.json"))["start_time"] for i in done}
json.dump(starts, open(sys.argv[2], "w"))
PY
"$exe" study run "$study" --out "$tmp/s" --resume --quiet || fail "the resumed study exited $?"
python3 - "$tmp/s" "$tmp/before.json" <<'PY' || fail "after --resume"
import csv, json, sys
d = sys.argv[1]
before = json.load(open(sys.argv[2]))
m = json.load(open(f"{d}/manifest.json"))
assert m["status"] == "complete" and m["counts"]["complete"] == 6, m
rows = list(csv.DictReader(open(f"{d}/summary.csv")))
assert all(r["status"] == "complete" for r in rows)
for i, t in before.items():  # finished before: not run again
    assert json.load(open(f"{d}/variants/{i}/manifest.json"))["start_time"] == t, i
PY
# Resuming into a folder of another study is refused.
set +e
"$exe" study run tests/data/studies/one_fails.yaml --out "$tmp/s" --resume >"$tmp/err2" 2>&1; rc=$?
set -e
[ "$rc" -eq 2 ] && grep -q "another study" "$tmp/err2" || fail "resume into another study's folder: exit $rc: $(cat "$tmp/err2")"
echo "study_resume: interrupted (exit $stopped_rc), resumed only the missing variants"
