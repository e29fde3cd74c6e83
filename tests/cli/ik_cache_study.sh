#!/usr/bin/env bash
# A straight-coxa study on two workers with ik.cache.train: both variants want the same front-leg
# network at once; it is trained once (one worker says so, one cache file), both variants walk
# with it, and a later run of the same geometry loads it without training.
source "$(dirname "$0")/lib/preamble.bash" "$@"
export BLABERUS_IK_CACHE="$tmp/cache"
study=tests/data/studies/coxa_cache.yaml
"$exe" study run "$study" --out "$tmp/s" --jobs 2 --quiet || fail "the study exited $?"
python3 - "$tmp/s" <<'PY' || fail "study summary"
import csv, json, sys
d = sys.argv[1]
assert json.load(open(f"{d}/manifest.json"))["status"] == "complete"
rows = list(csv.DictReader(open(f"{d}/summary.csv")))
assert len(rows) == 2 and all(r["status"] == "complete" for r in rows), rows
assert all(0 < float(r["RF mean foot position error [in]"]) < 2 for r in rows), rows
PY
trained=$(cat "$tmp"/s/logs/*.log | grep -c "note: training a front-leg IK network" || true)
[ "$trained" -eq 1 ] || fail "the front network was trained $trained times by two workers (want 1)"
! grep -q "training a middle\|training a rear" "$tmp"/s/logs/*.log || fail "middle or rear retrained: their geometry did not change"
[ "$(ls "$tmp"/cache/*.json | wc -l)" -eq 1 ] || fail "cache holds: $(ls "$tmp"/cache)"
[ -z "$(ls "$tmp"/cache/*.partial 2>/dev/null)" ] || fail "a partial cache file was left"
# The same geometry again, outside the study (the variant's own overrides from its manifest).
variant=$(ls -d "$tmp"/s/variants/* | head -1)
mapfile -t sets < <(python3 -c 'import json,sys; [print("--set=" + o) for o in json.load(open(sys.argv[1]))["overrides"]]' "$variant/manifest.json")
base=scenarios/air_walking_tripod.yaml
"$exe" run "$base" "${sets[@]}" --out "$tmp/again" >"$tmp/again.log" 2>&1 || fail "rerun: $(cat "$tmp/again.log")"
! grep -q "note: training" "$tmp/again.log" || fail "the second run trained again instead of loading the cache"
# Without the cache the same geometry is refused, naming the leg fingerprint.
set +e
"$exe" validate "$base" "${sets[@]}" --set ik.cache.train=false >"$tmp/refused.log" 2>&1; rc=$?
set -e
[ "$rc" -eq 2 ] && grep -q "leg_fingerprint" "$tmp/refused.log" || fail "without the cache: exit $rc: $(cat "$tmp/refused.log")"
echo "ik_cache_study: one training for two workers, reused by a later run"
