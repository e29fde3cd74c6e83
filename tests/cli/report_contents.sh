#!/usr/bin/env bash
# report.md of runs of shipped scenarios says what was run (scenario, every --set, backend, gait,
# commanded speed), gives every n/a its reason, puts the seed's numbers only beside the same kind
# of run, leaves body motion out of air walking, and shows joint errors as one joints x legs
# table; a left leg's stance slice is the mirror of the right one's.
source "$(dirname "$0")/lib/preamble.bash" "$@"
has() { grep -qF -- "$2" "$1" || fail "$(basename "$(dirname "$1")")/$(basename "$1") lacks '$2':
$(cat "$1")"; }
lacks() { if grep -qF -- "$2" "$1"; then fail "$(basename "$(dirname "$1")")/$(basename "$1") should not have '$2'"; fi; }

# A short tripod run: too few steps for periods; each n/a says why.
"$exe" run scenarios/gait_tripod.yaml --set gait.duration=1.5s --out "$tmp/gait" --quiet 2>/dev/null
r="$tmp/gait/report.md"
has "$r" "- scenario: \`scenarios/gait_tripod.yaml\`"
has "$r" "- overrides: \`--set gait.duration=1.5s\`"
has "$r" "- gait: pre-planned tripod, period 1.2 s, duty factor 0.5"
has "$r" "- commanded speed: "
has "$r" "| RF period | n/a [1] | s |"
grep -Eq '^\[1\] n/a: fewer than two lift-offs of RF in the second half of the run' "$r" || fail "no reason for the n/a period: $(cat "$r")"
if grep -E '\| n/a \|' "$r"; then fail "an n/a without a reason"; fi
python3 - "$tmp/gait/metrics.json" <<'PY'
import json, sys
m = json.load(open(sys.argv[1]))
bare = [k for k, v in m.items() if v["value"] is None and not v.get("why")]
assert not bare, f"metrics without a value or a reason: {bare}"
PY

# Air walking: the body is held, so no speed, bounce or falls; joint errors as one table.
"$exe" run scenarios/air_walking_cruse.yaml --set walking.duration=1.2s --set walking.settle=0.6s --set 'render.at=[]' \
  --out "$tmp/air" --quiet 2>/dev/null
r="$tmp/air/report.md"
has "$r" "- task: walking, air mode"
has "$r" "- gait: Cruse network"
has "$r" "- overrides: \`--set walking.duration=1.2s\`, \`--set walking.settle=0.6s\`, \`--set render.at=[]\`"
for gone in "| forward velocity |" "| body bounce" "| fell |" "| min body height |" "mean |error| |" "| Seed |"; do lacks "$r" "$gone"; done
has "$r" "### Joint tracking error [deg]: mean / max of actual - desired, in absolute value"
has "$r" "| joint | RF | RM | RR | LF | LM | LR |"
grep -Eq '^\| gamma \| [0-9.]+ / [0-9.]+ \| - \| - \| [0-9.]+ / [0-9.]+ \| - \| - \|$' "$r" || fail "no gamma row (front legs only): $(cat "$r")"
grep -Eq '^\| whole cycles used \| n/a \[[0-9]\] \|' "$r" || fail "Cruse: whole cycles n/a without its note"
has "$r" "n/a: no fixed cycle period"
grep -q '"RF.gamma mean |error|"' "$tmp/air/metrics.json" || fail "metrics.json keeps the per-joint rows"

# Ground walking, tripod: the seed's tripod number beside it, not the Cruse one.
"$exe" run scenarios/ground_walking_tripod.yaml --set walking.duration=1.2s --set walking.settle=0.6s --set 'render.at=[]' \
  --out "$tmp/ground" --quiet 2>/dev/null
r="$tmp/ground/report.md"
grep -Eq '^\| forward velocity \| .* \| in/s \| 7.32 \(ch. 7.3, tripod on the ground\) \|' "$r" || fail "no tripod seed speed: $(cat "$r")"
lacks "$r" "6.47 ("
# Supported walking is not the seed's ground walking: no seed numbers beside it.
"$exe" run scenarios/supported_walking.yaml --set walking.duration=0.6s --set walking.settle=0.3s --set 'render.at=[]' \
  --out "$tmp/supported" --quiet 2>/dev/null
lacks "$tmp/supported/report.md" "7.32 (ch. 7.3"  # the seed's entry: a wall-clock figure (real-time factor) may read 7.32
lacks "$tmp/supported/report.md" "fig. 65"

# Stance slices: the left rear leg's mirror slice has the right rear leg's stance length.
"$exe" run scenarios/workspace_right_legs.yaml --set 'workspace.legs=[RR,LR]' --out "$tmp/ws" --quiet
python3 - "$tmp/ws/metrics.json" <<'PY'
import json, sys
m = json.load(open(sys.argv[1]))
rr, lr = m["RR stance length at z = -8 in, y = -10 in"], m["LR stance length at z = -8 in, y = 10 in"]
assert rr["value"] is not None and lr["value"] is not None, (rr, lr)
assert abs(rr["value"] - lr["value"]) < 1e-9, (rr, lr)
PY
echo "report_contents: all checks passed"
