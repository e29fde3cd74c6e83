#!/usr/bin/env bash
# The README's command that records behaviour golden files, run as written in a scratch copy of
# the repository (it rewrites tests/data/golden/behaviour/): recording a case again under the
# same build reproduces the committed file's metrics and column hashes.
set -euo pipefail
exe="$1"
root="$2"
tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
mkdir -p "$tmp/tests/golden" "$tmp/tests/data/golden/behaviour" "$tmp/build/test"
cp "$root/tests/golden/behaviour.py" "$tmp/tests/golden/"
ln -s "$root/scenarios" "$tmp/scenarios"
ln -s "$root/tests/lsan.supp" "$tmp/tests/lsan.supp"
ln -s "$exe" "$tmp/build/test/blaberus"
cd "$tmp"
python3 tests/golden/behaviour.py record --cli build/test/blaberus gait_tripod >/dev/null
python3 - "$root/tests/data/golden/behaviour/gait_tripod.json" "$tmp/tests/data/golden/behaviour/gait_tripod.json" <<'PY'
import json, sys
old, new = (json.load(open(p)) for p in sys.argv[1:3])
renamed = {k.replace("gait.", "leg.", 1) if k.split(".")[1:2] and k.split(".")[1] in ("RF", "RM", "RR", "LF", "LM", "LR") else k: v
           for k, v in old["columns"].items()}
assert new["metrics"] == old["metrics"], "metrics differ from the committed golden file"
for k, v in renamed.items():
    assert new["columns"].get(k) == v, f"column {k} differs from the committed golden file"
assert new["command"] == old["command"], (new["command"], old["command"])
PY
echo "golden_record: recording gait_tripod again reproduces the committed golden file"
