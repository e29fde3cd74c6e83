#!/usr/bin/env bash
# The README's hardware-in-the-loop block, run as written in a copy of the scenarios and hardware
# data, with the binaries under test as ./build/release/blaberus and ./build/release/blaberus-board.
source "$(dirname "$0")/lib/preamble.bash" "$@"
block=$(python3 - "$root/README.md" <<'PY'
import re, sys
m = re.search(r"\nHardware in the loop, on one machine[^\n]*\n[^\n]*\n\n```sh\n(.*?)\n```", open(sys.argv[1]).read(), re.S)
print(m.group(1) if m else "")
PY
)
[ -n "$block" ] || fail "the README has no hardware-in-the-loop block"
grep -q "blaberus-board" <<< "$block" || fail "the block does not start the emulator: $block"
cp -r scenarios hardware meshes "$tmp/"
mkdir -p "$tmp/build/release" "$tmp/output"
ln -s "$exe" "$tmp/build/release/blaberus"
ln -s "$(dirname "$exe")/blaberus-board" "$tmp/build/release/blaberus-board"
cd "$tmp"
bash -e -c "$block" > "$tmp/out" 2>&1 || fail "the README's hardware block failed: $(tail -20 "$tmp/out")"
run=$(ls -d output/hardware_air_walking-* | head -1)
python3 -c "import json,sys; m=json.load(open(sys.argv[1])); assert m['status']=='complete', m['status']" "$run/manifest.json" \
  || fail "the hardware run did not complete"
