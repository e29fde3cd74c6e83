#!/usr/bin/env bash
# `blaberus signals RUN [PATTERN]` lists what runs of shipped scenarios recorded, with units and
# rates; a pattern that matches nothing is exit 2 with near patterns that do match, in `signals`
# and in `plot` alike; air is in litres at standard conditions (L), not a made-up unit.
source "$(dirname "$0")/lib/preamble.bash" "$@"

"$exe" run scenarios/gait_tripod.yaml --set gait.duration=1.2s --out "$tmp/gait" --quiet
all="$("$exe" signals "$tmp/gait")"
grep -Eq '^joint\.RF\.alpha\.q +rad +[0-9]+ +[0-9.]+ Hz' <<<"$all" || fail "no joint.RF.alpha.q row in rad with its rate: $all"
grep -Eq '^[0-9]+ of [0-9]+ signals in .*signals\.csv' <<<"$all" || fail "no summary line: $all"
rf="$("$exe" signals "$tmp/gait" 'joint.RF.*.q')"
[ "$(grep -c '^joint\.RF\.' <<<"$rf")" -eq 5 ] || fail "expected the five RF joint angles: $rf"
grep -q '^5 of ' <<<"$rf" || fail "summary should count 5: $rf"
# The pattern of the --help example.
grep -q '^10 of ' <<<"$("$exe" signals "$tmp/gait" 'joint.RF.**')" || fail "the --help example's pattern should list RF's 10 joint signals"

# No match: exit 2, and the near pattern that does match.
set +e; o="$("$exe" signals "$tmp/gait" 'leg.RF.*.q' 2>&1)"; rc=$?; set -e
[ "$rc" -eq 2 ] || fail "no match should be exit 2, got $rc: $o"
grep -q "did you mean .*'joint.RF.\*.q'" <<<"$o" || fail "signals: no near pattern suggested: $o"
set +e; o="$("$exe" plot "$tmp/gait" --signal 'leg.RF.*.q' 2>&1)"; rc=$?; set -e
[ "$rc" -eq 2 ] || fail "plot: no match should be exit 2, got $rc: $o"
grep -q "did you mean .*'joint.RF.\*.q'" <<<"$o" || fail "plot: no near pattern suggested: $o"
set +e; o="$("$exe" signals "$tmp/gait" 'zzz.qqq' 2>&1)"; rc=$?; set -e
[ "$rc" -eq 2 ] && grep -q "blaberus signals RUN" <<<"$o" || fail "far pattern: expected exit 2 and a pointer to the list: $rc $o"

# A Bullet run logged to HDF5: the air signal is L with its standard conditions described.
"$exe" run scenarios/single_leg_air.yaml --set walking.duration=0.3s --set walking.settle=0.15s --set 'render.at=[]' \
  --set output.signals=hdf5 --out "$tmp/air" --quiet
air="$("$exe" signals "$tmp/air" air_used)"
grep -Eq '^air_used +L +[0-9]+ .*at standard conditions' <<<"$air" || fail "air_used should be L at standard conditions: $air"
grep -q "signals.h5" <<<"$air" || fail "expected the HDF5 file to be read: $air"
if "$exe" signals "$tmp/air" | grep -q 'std_l'; then fail "a signal still has the unit std_l"; fi
grep -q '"unit": "L"' "$tmp/air/metrics.json" || fail "metrics.json should state air in L: $(grep -A2 air "$tmp/air/metrics.json")"
echo "signals_command: all checks passed"
