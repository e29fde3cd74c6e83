#!/usr/bin/env bash
# engine/tools/ground_sensitivity.sh, short: every variant of the seed's ground (the defaults, then
# stiffness, damping and friction one at a time) gives a row with a finite ground speed and bounce.
source "$(dirname "$0")/lib/preamble.bash" "$@"

bash engine/tools/ground_sensitivity.sh "$exe" "$tmp/table.md" --duration 4.8s --keep "$tmp/runs"
[ -s "$tmp/table.md" ] || fail "no table written"
python3 - "$tmp/table.md" "$tmp/runs" <<'PY'
import math, sys
lines = open(sys.argv[1]).read().splitlines()
assert lines[0] == "| parameter | value | ground speed [in/s] | bounce peak-to-peak [in] |", lines[0]
rows = [l for l in lines[2:] if l.startswith("|")]
params = [r.split("|")[1].strip() for r in rows]
assert params.count("defaults") == 1 and params.count("stiffness") == 3 and params.count("damping") == 3 and params.count("friction") == 3, params
for r in rows:
    cells = [c.strip() for c in r.strip("|").split("|")]
    assert len(cells) == 4, r
    for c in cells[2:]:
        assert math.isfinite(float(c)), r
# Each variant ran on the seed's ground with its own key set.
import json, glob
runs = sorted(glob.glob(sys.argv[2] + "/run*/manifest.json"))
assert len(runs) == len(rows), (len(runs), len(rows))
for m in map(lambda p: json.load(open(p)), runs):
    assert "dynamics.ground.model=spring_damper" in m["overrides"], m["overrides"]
PY
