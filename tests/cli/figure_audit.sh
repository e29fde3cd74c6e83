#!/usr/bin/env bash
# Every figure the shipped scenarios draw, checked for units, legends and text size
# (tests/cli/figure_audit.py says how), and put on a contact sheet by `blaberus sheet`.
set -euo pipefail
tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT
python3 "$(dirname "$0")/figure_audit.py" "$1" "$2" --sheet "$tmp/sheet.png"
python3 - "$tmp/sheet.png" <<'PY'
import struct, sys
d = open(sys.argv[1], "rb").read(24)
assert d[:8] == b"\x89PNG\r\n\x1a\n", "the contact sheet is not a PNG"
w, h = struct.unpack(">II", d[16:24])
assert w == 8 + 6 * (260 + 8), f"6 columns of 260 px cells expected, width {w}"
assert h > 10 * 195, f"a sheet of every figure should have many rows, height {h}"
PY
set +e; o="$("$1" sheet "$2/README.md" -o "$tmp/bad.png" 2>&1)"; rc=$?; set -e
[ "$rc" -eq 2 ] || { echo "FAIL: a file that is not a PNG should be exit 2, got $rc: $o" >&2; exit 1; }
[ ! -e "$tmp/bad.png" ] || { echo "FAIL: a refused sheet wrote its file" >&2; exit 1; }
echo "figure_audit: all checks passed"
