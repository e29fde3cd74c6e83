#!/usr/bin/env bash
# Sensitivity of ground walking on the seed's ground (dynamics.ground.model: spring_damper) to its
# assumed stiffness, damping and friction: scenarios/ground_walking_tripod.yaml once at the
# defaults and then with one key changed at a time, three values around each default;
# writes a markdown table of ground speed and body bounce from each run's metrics.json.
#   engine/tools/ground_sensitivity.sh <blaberus> <table.md> [--duration <time, e.g. 12s>] [--keep <dir>]
# The duration defaults to the scenario's own; metrics are taken after its settle time, so a
# duration shorter than settle + one gait cycle (2.4 s + 1.2 s) gives no speed.
set -euo pipefail
usage() { echo "usage: $0 <blaberus> <table.md> [--duration <time>] [--keep <dir>]" >&2; exit 2; }
[ $# -ge 2 ] || usage
exe="$1"; out="$2"; shift 2
duration=""; keep=""
while [ $# -gt 0 ]; do
  case "$1" in
    --duration) [ $# -ge 2 ] || usage; duration="$2"; shift 2 ;;
    --keep) [ $# -ge 2 ] || usage; keep="$2"; shift 2 ;;
    *) usage ;;
  esac
done
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
scenario="scenarios/ground_walking_tripod.yaml"
work="${keep:-$(mktemp -d)}"
[ -n "$keep" ] || trap 'rm -rf "$work"' EXIT
mkdir -p "$work"

# parameter | value as shown | the --set it takes ("" for the defaults). The defaults: 20 kN/m,
# 450 N s/m (damping ratio 0.71 for a tripod's 5 kg share), friction the tube foot's 0.9.
variants=(
  "defaults|20 kN/m, 450 N s/m, 0.9|"
  "stiffness|10 kN/m|dynamics.ground.stiffness=10000 N/m"
  "stiffness|40 kN/m|dynamics.ground.stiffness=40000 N/m"
  "stiffness|100 kN/m|dynamics.ground.stiffness=100000 N/m"
  "damping|150 N s/m (ratio 0.24)|dynamics.ground.damping=150 N*s/m"
  "damping|630 N s/m (ratio 1.0)|dynamics.ground.damping=630 N*s/m"
  "damping|1200 N s/m (ratio 1.9)|dynamics.ground.damping=1200 N*s/m"
  "friction|0.35 (the claw foot's)|dynamics.ground.friction=0.35"
  "friction|0.6|dynamics.ground.friction=0.6"
  "friction|1.2|dynamics.ground.friction=1.2"
)

i=0
for v in "${variants[@]}"; do
  IFS='|' read -r param value set <<<"$v"
  args=(run "$scenario" --quiet --out "$work/run$i" --set dynamics.ground.model=spring_damper)
  [ -z "$set" ] || args+=(--set "$set")
  [ -z "$duration" ] || args+=(--set "walking.duration=$duration")
  # A run that falls or diverges still writes its metrics (exit 1): the table says so.
  (cd "$root" && "$exe" "${args[@]}") >"$work/run$i.log" 2>&1 || true
  printf '%s|%s|%s\n' "$param" "$value" "$work/run$i" >>"$work/rows"
  i=$((i + 1))
done

python3 - "$work/rows" "$out" "$duration" <<'PY'
import json, math, sys
rows, out, duration = sys.argv[1], sys.argv[2], sys.argv[3]
lines = ["| parameter | value | ground speed [in/s] | bounce peak-to-peak [in] |", "|---|---|---|---|"]
notes = []
for row in open(rows).read().splitlines():
    param, value, run = row.split("|")
    try:
        m = json.load(open(run + "/metrics.json"))
        speed = m["forward velocity"]["value"]
        bounce = m["body bounce peak-to-peak"]["value"]
        if m.get("fell", {}).get("value"):
            notes.append(f"{param} {value}: the robot fell")
    except (OSError, KeyError, ValueError) as e:
        speed = bounce = None
        notes.append(f"{param} {value}: no metrics ({e.__class__.__name__}; see its log)")
    fmt = lambda x: "n/a" if x is None or not math.isfinite(x) else f"{x:.2f}"
    lines.append(f"| {param} | {value} | {fmt(speed)} | {fmt(bounce)} |")
text = "\n".join(lines) + "\n"
if notes:
    text += "\n" + "\n".join("- " + n for n in notes) + "\n"
open(out, "w").write(text)
PY
