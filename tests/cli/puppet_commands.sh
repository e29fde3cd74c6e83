#!/usr/bin/env bash
# blaberus puppet plan | check | record and walking.puppet.file, starting with the README's block:
# a planned file passes the check; one with a target outside the ROM and one too fast fail it, naming the
# row, joint, value and limit at the file's line:col, in `puppet check`, `validate` and `run`
# (exit 2, no run folder); a malformed file is exit 2 at its line:col; a playback commands the
# file's targets on Bullet (recorded back from the run, they are the file) and on the kinematic
# plant, holds its last row past its end and says so.
source "$(dirname "$0")/lib/preamble.bash" "$@"
source "$(dirname "$0")/lib/readme_block.bash"
scenario=scenarios/air_walking_tripod.yaml
expect_exit() {  # expect_exit CODE OUTFILE COMMAND...
  local want=$1 out=$2
  shift 2
  set +e; "$@" > "$out" 2>&1; local rc=$?; set -e
  [ "$rc" = "$want" ] || fail "exit $rc, not $want: $* -> $(head -c 2000 "$out")"
}

# The README's block ("Puppet files") as written, in a copy of the scenarios: plan 2 s at 100 Hz
# offline, check it, play it on Bullet for 2.5 s, record the playback back at 50 Hz.
block=$(readme_block "Puppet files")
[ -n "$block" ] || fail "the README has no puppet block"
readme_workspace "$tmp/w"
(cd "$tmp/w" && bash -e -c "$block") > "$tmp/readme.out" 2>&1 || fail "the README's puppet block failed: $(tail -20 "$tmp/readme.out")"
grep -q "wrote output/tripod.puppet.csv: 201 rows at 100 Hz" "$tmp/readme.out" || fail "plan: $(cat "$tmp/readme.out")"
grep -q "^ok: every joint" "$tmp/readme.out" || fail "check of the planned file: $(cat "$tmp/readme.out")"
cp "$tmp/w/output/tripod.puppet.csv" "$tmp/plan.csv"
head -1 "$tmp/plan.csv" | grep -qx "# blaberus puppet 1" || fail "no format line"
grep -qx "# rate: 100" "$tmp/plan.csv" || fail "no rate line"
grep -q "^t,RF.gamma,RF.beta,RF.alpha,RF.cf,RF.ft,RM.beta," "$tmp/plan.csv" || fail "the header row: $(sed -n 6p "$tmp/plan.csv")"
"$exe" puppet check "$scenario" "$tmp/plan.csv" > "$tmp/out" || fail "check of the planned file: $(cat "$tmp/out")"
grep -q "^ok: every joint" "$tmp/out" || fail "check: $(cat "$tmp/out")"
expect_exit 2 "$tmp/out" "$exe" puppet plan "$scenario" -o "$tmp/x.csv" --rate 300
grep -q "300 Hz does not divide the control rate" "$tmp/out" || fail "plan --rate 300: $(cat "$tmp/out")"

# A target outside the ROM (row 51, RF.cf) and a step too fast (row 31, LM.beta +20 deg in 10 ms),
# each in its own copy; the line of row N is N + 6.
python3 - "$tmp/plan.csv" "$tmp" <<'PY'
import sys
lines = open(sys.argv[1]).read().split("\n")
header = lines[5].split(",")
def edit(name, row, joint, f):
    out = list(lines)
    cells = out[5 + row].split(",")
    i = header.index(joint)
    cells[i] = f"{f(float(cells[i])):.4f}"
    out[5 + row] = ",".join(cells)
    open(f"{sys.argv[2]}/{name}.csv", "w").write("\n".join(out))
    return sum(len(c) + 1 for c in cells[:i]) + 1  # the cell's column
open(f"{sys.argv[2]}/cols", "w").write(f"{edit('rom', 51, 'RF.cf', lambda v: 170.0)} {edit('fast', 31, 'LM.beta', lambda v: v + 20)}\n")
PY
read -r rom_col fast_col < "$tmp/cols"
expect_exit 2 "$tmp/out" "$exe" puppet check "$scenario" "$tmp/rom.csv"
grep -q "rom.csv:57:$rom_col: error: RF.cf at row 51 (t = 0.500 s) is 170.00 deg, above its ROM (design set" "$tmp/out" || fail "check, ROM: $(cat "$tmp/out")"
grep -q "^RF.cf .*out of ROM from row 51" "$tmp/out" || fail "check's table, ROM: $(cat "$tmp/out")"
expect_exit 2 "$tmp/out" "$exe" puppet check "$scenario" "$tmp/fast.csv"
grep -q "fast.csv:37:$fast_col: error: LM.beta at row 31 (t = 0.300 s) steps .* deg/s at 100 Hz, above the limit 500.0 deg/s" "$tmp/out" \
  || fail "check, speed: $(cat "$tmp/out")"
grep -q "FAIL: 1 of 24 joints" "$tmp/out" || fail "check's verdict: $(cat "$tmp/out")"
# A higher limit passes it; validate and run refuse it like check, before any run folder exists.
"$exe" puppet check "$scenario" "$tmp/fast.csv" --set walking.puppet.max_joint_speed=5000deg/s > /dev/null || fail "a higher limit"
expect_exit 2 "$tmp/out" "$exe" validate "$scenario" --set "walking.puppet.file=$tmp/fast.csv"
grep -q "fast.csv:37:$fast_col: error: LM.beta at row 31" "$tmp/out" || fail "validate: $(cat "$tmp/out")"
expect_exit 2 "$tmp/out" "$exe" run "$scenario" --set "walking.puppet.file=$tmp/rom.csv" --out "$tmp/never" --quiet
grep -q "rom.csv:57:$rom_col: error: RF.cf at row 51" "$tmp/out" || fail "run: $(cat "$tmp/out")"
[ ! -e "$tmp/never" ] || fail "a refused puppet file made a run folder"

# Malformed files: exit 2 at line:col, in check and in run.
sed '9s/^0.020000,[^,]*,/0.020000,oops,/' "$tmp/plan.csv" > "$tmp/bad.csv"
expect_exit 2 "$tmp/out" "$exe" puppet check "$scenario" "$tmp/bad.csv"
grep -q "bad.csv:9:10: error: RF.gamma is 'oops', not a finite number" "$tmp/out" || fail "a non-number: $(cat "$tmp/out")"
sed '9s/^0.020000,/0.025000,/' "$tmp/plan.csv" > "$tmp/bad.csv"
expect_exit 2 "$tmp/out" "$exe" run "$scenario" --set "walking.puppet.file=$tmp/bad.csv" --out "$tmp/never" --quiet
grep -q "bad.csv:9:1: error: t = 0.025000 s, but row 3 at 100 Hz is at t = 0.020000 s" "$tmp/out" || fail "a time off the rate: $(cat "$tmp/out")"
sed '6s/RF.cf/RF.femur/' "$tmp/plan.csv" > "$tmp/bad.csv"
expect_exit 2 "$tmp/out" "$exe" puppet check "$scenario" "$tmp/bad.csv"
grep -q "bad.csv:6:[0-9]*: error: column 'RF.femur' is no joint" "$tmp/out" || fail "an unknown column: $(cat "$tmp/out")"
expect_exit 2 "$tmp/out" "$exe" validate "$scenario" --set walking.puppet.file=no_such.csv
grep -q "'walking.puppet.file': no puppet file at" "$tmp/out" || fail "a missing file: $(cat "$tmp/out")"
expect_exit 2 "$tmp/out" "$exe" validate scenarios/gait_tripod.yaml --set "walking.puppet.file=$tmp/plan.csv"
grep -q "a puppet file plays in the walking task only" "$tmp/out" || fail "the gait task: $(cat "$tmp/out")"

# The README's playback (Bullet, 2.5 s: half a second past the file's end), recorded back at 50 Hz:
# the file (every other row) up to 2 s, then its last row.
walk="$tmp/w/output/puppet_walk"
grep -q "The puppet file ends at 2 s: the run held its last row for the remaining 0.5 s." "$walk/report.md" || fail "no note of the held last row"
grep -q "targets: puppet file" "$walk/report.md" || fail "the report does not name the puppet file"
grep -q "125 rows at 50 Hz" "$tmp/readme.out" || fail "record: $(cat "$tmp/readme.out")"
expect_exit 2 "$tmp/out" "$exe" puppet record "$walk" -o "$tmp/x.csv" --rate 200
grep -q "200 Hz is above the run's log rate 100 Hz" "$tmp/out" || fail "record --rate 200: $(cat "$tmp/out")"
python3 - "$tmp/plan.csv" "$tmp/w/output/puppet_walk.puppet.csv" "$walk/walking_metrics.json" <<'PY' || fail "the playback's targets"
import json, sys
def rows(f):
    ls = [l for l in open(f).read().split("\n") if l and not l.startswith("#")]
    return ls[0].split(","), [[float(c) for c in l.split(",")] for l in ls[1:]]
h1, plan = rows(sys.argv[1])
h2, back = rows(sys.argv[2])
assert h1 == h2, (h1, h2)  # the same joints and stance columns
joints = [i for i, n in enumerate(h1) if "." in n and not n.startswith("stance.")]
assert len(joints) == 24 and len(back) == 125, (len(joints), len(back))
worst = 0
for r, row in enumerate(back):
    want = plan[min(2 * r, len(plan) - 1)]
    assert abs(row[0] - r / 50) < 1e-9, row[0]
    worst = max(worst, max(abs(row[i] - want[i]) for i in joints))
    assert row[25:] == want[25:], (r, row[25:], want[25:])  # stance
assert worst < 2e-4, worst  # the file's four decimals
m = json.load(open(sys.argv[3]))
p = m["run"]["puppet"]
assert p["rows"] == 201 and p["rate_hz"] == 100 and abs(p["duration_s"] - 2) < 1e-9 and abs(p["last_row_held_s"] - 0.5) < 0.02, p
assert m["run"]["backend"] == "bullet" and m["run"]["status"] == "completed", m["run"]
PY

# The same file on the kinematic plant (1 s): its targets are the file's.
"$exe" run "$scenario" --set backend=kinematic --set walking.duration=1s --set walking.settle=0.5s --set "walking.puppet.file=$tmp/plan.csv" \
  --set render=null --out "$tmp/kin" --quiet || fail "the kinematic playback exited $?"
python3 - "$tmp/plan.csv" "$tmp/kin" <<'PY' || fail "the kinematic playback's targets"
import csv, json, math, sys
rows = [l.split(",") for l in open(sys.argv[1]).read().split("\n") if l and not l.startswith("#")]
log = [{k.split(" [")[0]: v for k, v in r.items()} for r in csv.DictReader(open(sys.argv[2] + "/signals.csv"))]
assert len(log) == 100, len(log)
for k in (0, 37, 99):
    for j in ("RF.gamma", "LR.ft"):
        assert abs(math.degrees(float(log[k][f"joint.{j}.q_des"])) - float(rows[1 + k][rows[0].index(j)])) < 1e-3, (k, j)
assert json.load(open(sys.argv[2] + "/walking_metrics.json"))["run"]["backend"] == "kinematic"
PY
