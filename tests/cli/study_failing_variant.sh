#!/usr/bin/env bash
# A variant that fails (a divergence guard no motion passes) is recorded failed with its message
# and exit status; the other variants complete (and their snapshots make the contact sheet); the
# study exits non-zero and says failed.
source "$(dirname "$0")/lib/preamble.bash" "$@"
set +e
"$exe" study run tests/data/studies/one_fails.yaml --out "$tmp/s" --jobs 2 --quiet 2>"$tmp/err"
rc=$?
set -e
[ "$rc" -eq 1 ] || fail "exit $rc, not 1: $(cat "$tmp/err")"
python3 - "$tmp/s" <<'PY' || fail "summary"
import csv, json, sys
d = sys.argv[1]
rows = list(csv.DictReader(open(f"{d}/summary.csv")))
assert [r["status"] for r in rows] == ["complete", "failed", "complete"], rows
assert rows[1]["exit_status"] == "1" and "diverged" in rows[1]["message"], rows[1]
assert rows[1]["RF mean foot position error [in]"] == "" and rows[0]["RF mean foot position error [in]"] != ""
m = json.load(open(f"{d}/manifest.json"))
assert m["status"] == "failed" and "1 of 3" in m["error"], m
assert "failed" in open(f"{d}/summary.md").read()
import os  # the two complete variants rendered: their snapshots make the contact sheet
assert os.path.getsize(f"{d}/contact_sheet.png") > 5000
assert "contact_sheet.png" in open(f"{d}/report.md").read()
PY
echo "study_failing_variant: marked failed, the rest complete, exit 1"
