#!/usr/bin/env bash
# The README's "Running on the robot" block, run as written in a copy of the scenarios and
# hardware data with the binaries under test as ./build/release/blaberus and blaberus-board, in a
# pseudo-terminal with an operator who confirms every valve and reads the emulator's --truth file
# when asked for a measured angle or a gauge reading.
source "$(dirname "$0")/lib/preamble.bash" "$@"
block=$(python3 - "$root/README.md" <<'PY'
import re, sys
m = re.search(r"\nThe whole day, on one machine.*?```sh\n(.*?)\n```", open(sys.argv[1]).read(), re.S)
print(m.group(1) if m else "")
PY
)
[ -n "$block" ] || fail "the README has no 'The whole day, on one machine' block"
for tool in "hw check" "hw monitor" "hw valves" "hw calibrate angles" "hw calibrate pressures"; do
  grep -q "$tool" <<< "$block" || fail "the block does not run $tool"
done
cp -r scenarios hardware meshes "$tmp/"
mkdir -p "$tmp/build/release" "$tmp/output"
ln -s "$exe" "$tmp/build/release/blaberus"
ln -s "$(dirname "$exe")/blaberus-board" "$tmp/build/release/blaberus-board"
cd "$tmp"
printf '%s\n' "$block" > block.sh
OPERATOR_LIB="$root/tests/cli/lib" python3 - <<'PY' || fail "the README's robot block"
import os, sys
sys.path.insert(0, os.environ["OPERATOR_LIB"])
from lab_operator import drive, truth
gauge = lambda m: "%.1f" % truth("output/truth.csv")[m.group(1)]
rc, out = drive(["bash", "-e", "block.sh"], [
    (r"instead: ", lambda m: "y"),
    (r"(\S+) at its [a-z ]+ reads .*measured angle \[deg\]: ", gauge),
    (r"(\S+) held near .* reference gauge \[psi\]: ", gauge)], timeout=400)
print(out[-3000:])
assert rc == 0, rc
for f in ("valves.csv", "joint_calibration.csv", "pressure_calibration.csv", "joint_calibration.pairs.csv"):
    assert os.path.exists("output/" + f), f
assert "every channel plausible" in out
assert "4 of 4 valves tested, 4 confirmed" in out
PY
run=$(ls -d output/hardware_air_walking-* | head -1)
python3 - "$run" <<'PY' || fail "the hardware run of the block"
import json, sys
m = json.load(open(sys.argv[1] + "/manifest.json"))
assert m["status"] == "complete", m["status"]
p = json.load(open(sys.argv[1] + "/walking_metrics.json"))["hardware"]["pressurisation"]
assert p["up"]["status"] == "completed" and p["down"]["status"] == "completed", p
PY
