#!/usr/bin/env bash
# `blaberus run`: --out writes exactly there, refuses a non-empty folder without touching it,
# new runs get their own folder under the output root, and the manifest tells the status.
set -euo pipefail
exe="$1"; root="$2"
cd "$root"
tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

"$exe" run scenarios/workspace_rear.yaml --out "$tmp/run1" --set workspace.samples_per_joint=5 --quiet
for f in manifest.json metrics.json report.md workspace_RR.csv workspace_extents.json \
         figures/workspace_RR_xy.png figures/workspace_RR_xz.svg figures/workspace_RR_yz.png; do
  [ -s "$tmp/run1/$f" ] || fail "missing $f"
done
[ -z "$(find "$tmp/run1" -name '*.partial')" ] || fail ".partial files left behind"
python3 - "$tmp/run1" <<'PY'
import json, sys, csv
d = sys.argv[1]
m = json.load(open(d + "/manifest.json"))
assert m["status"] == "complete", m["status"]
assert len(m["model_fingerprint"]) == 16
assert m["scenario"]["workspace"]["samples_per_joint"] == 5, "the --set override is in the resolved scenario"
assert m["overrides"] == ["workspace.samples_per_joint=5"]
rows = list(csv.reader(open(d + "/workspace_RR.csv")))
assert rows[0] == ["beta [rad]", "cf [rad]", "ft [rad]", "x [m]", "y [m]", "z [m]"], rows[0]
assert len(rows) == 1 + 5 ** 3, len(rows)
ext = json.load(open(d + "/workspace_extents.json"))["RR"]
xs = [float(r[3]) for r in rows[1:]]
assert abs(min(xs) - ext["x_m"][0]) < 1e-12 and abs(max(xs) - ext["x_m"][1]) < 1e-12
report = open(d + "/report.md").read()
assert "figures/workspace_RR_xy.png" in report and "RR foot x min" in report
PY

# A non-empty --out folder is refused (exit 2) and left as it was.
before="$(cd "$tmp/run1" && find . -type f -exec md5sum {} + | sort)"
set +e; out="$("$exe" run scenarios/workspace_rear.yaml --out "$tmp/run1" 2>&1)"; rc=$?; set -e
[ "$rc" -eq 2 ] || fail "expected exit 2 for a non-empty --out, got $rc: $out"
grep -q "not empty" <<<"$out" || fail "message does not say the folder is not empty: $out"
after="$(cd "$tmp/run1" && find . -type f -exec md5sum {} + | sort)"
[ "$before" = "$after" ] || fail "refused run changed the existing folder"

# Without --out: a new folder <scenario>-<UTC timestamp>-<id> per run, never reused.
"$exe" run scenarios/workspace_rear.yaml --output-root "$tmp/out" --set workspace.samples_per_joint=3 --quiet
"$exe" run scenarios/workspace_rear.yaml --output-root "$tmp/out" --set workspace.samples_per_joint=3 --quiet
n="$(find "$tmp/out" -mindepth 1 -maxdepth 1 -type d -regextype posix-extended \
      -regex '.*/workspace_rear-[0-9]{8}T[0-9]{6}Z-[0-9a-f]{6}' | wc -l)"
[ "$n" -eq 2 ] || fail "expected 2 run folders, found $n: $(ls "$tmp/out")"

# Bad input never creates a run folder.
set +e; "$exe" run scenarios/workspace_rear.yaml --output-root "$tmp/bad" --set workspace.legs=[XX] >/dev/null 2>&1; rc=$?; set -e
[ "$rc" -eq 2 ] || fail "unknown leg: expected exit 2, got $rc"
[ ! -e "$tmp/bad" ] || [ -z "$(ls -A "$tmp/bad")" ] || fail "bad input created a run folder"
echo "run_command: all checks passed"
