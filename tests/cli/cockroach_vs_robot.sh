#!/usr/bin/env bash
# The shipped cockroach_vs_robot study (seed 9.5, table 13) with its documented short settings
# (README "Design studies"): both variants complete, the summary's rows are the variants' own
# animal_range.csv, and that table is checked by hand against table 13's animal ranges and the
# design ROM the gait plans in (the robot's RF gamma cannot reach below -52.16 deg, the animal's
# goes to -100 deg). Then one short run in the cockroach convention with the synthetic animal
# history (the same shortfalls, CF 90 deg higher, the history drawn), and bad input refused.
source "$(dirname "$0")/lib/preamble.bash" "$@"
"$exe" study run scenarios/studies/cockroach_vs_robot.yaml --out "$tmp/study" --jobs 2 --quiet \
  --set walking.duration=4s --set walking.settle=1.2s || fail "cockroach_vs_robot exited $?"
python3 - "$tmp/study" <<'PY' || fail "cockroach_vs_robot summary: $(cat "$tmp"/study/summary.md)"
import csv, json, sys
d = sys.argv[1]
rows = {r["walking.mode"]: r for r in csv.DictReader(open(f"{d}/summary.csv"))}
assert set(rows) == {"air", "supported"} and all(r["status"] == "complete" for r in rows.values()), rows
# Table 13's "animal walking" column, typed from the seed (Robot V's convention, degrees).
animal = {"RF.gamma": (-100, -45), "RF.beta": (-5, 20), "RF.alpha": (25, 55), "RF.cf": (30, 70), "RF.ft": (-15, 45),
          "RM.beta": (-5, 20), "RM.alpha": (37, 47), "RM.cf": (18, 68), "RM.ft": (10, 40),
          "RR.beta": (-25, -5), "RR.cf": (3, 70), "RR.ft": (-25, 25)}
# Its "Dan's desired ROM" column (the robot file's `desired` set).
desired = {"RF.gamma": (-52.16, -12.16), "RF.cf": (-20, 30), "RM.beta": (-80, -50), "RR.ft": (-30, 45)}
plan = json.load(open(f"{d}/study.json"))
for mode, r in rows.items():
    table = {t["joint"]: t for t in csv.DictReader(open(f"{d}/variants/{r['id']}/animal_range.csv"))}
    assert set(table) == set(animal), (mode, sorted(table))
    short = 0
    for joint, (lo, hi) in animal.items():
        t = table[joint]
        assert t["convention"] == "engine", t
        assert (float(t["animal_min_deg"]), float(t["animal_max_deg"])) == (lo, hi), (joint, t)
        if joint in desired:
            assert abs(float(t["reference_min_deg"]) - desired[joint][0]) < 1e-9 and abs(float(t["reference_max_deg"]) - desired[joint][1]) < 1e-9, t
        mn, mx = float(t["measured_min_deg"]), float(t["measured_max_deg"])
        assert mn <= mx and int(t["samples"]) > 200, t
        # By hand: short at the low end by how far the robot's lowest angle stays above the animal's, at the high end likewise.
        low, high = max(0.0, mn - lo), max(0.0, hi - mx)
        assert abs(float(t["short_low_deg"]) - low) < 1e-6 and abs(float(t["short_high_deg"]) - high) < 1e-6, (joint, t, low, high)
        cover = max(0.0, min(mx, hi) - max(mn, lo)) / (hi - lo)
        assert abs(float(t["coverage"]) - cover) < 1e-6, (joint, t, cover)
        is_short = low > 1 or high > 1  # the study's tolerance, 1 deg
        assert t["short"] == ("1" if is_short else "0"), (joint, t)
        short += is_short
        # The summary's row is the table's, both ends together.
        assert abs(float(r[f"{joint} short of the animal range [deg]"]) - (low + high)) < 1e-6, (joint, r)
    assert int(r["joints short of the animal range"]) == short, (mode, r["joints short of the animal range"], short)
    # The design ROM the gait plans in stops RF gamma at -52.16 deg, the animal reaches -100 deg
    # (seed 9.5: "the cockroach's coxa rotates inside more"); RF CF stops at 50 deg, the animal's reaches 70.
    assert float(table["RF.gamma"]["short_low_deg"]) > 100 - 52.16 - 2, table["RF.gamma"]
    assert float(table["RF.cf"]["short_high_deg"]) > 70 - 50 - 2, table["RF.cf"]
    for f in ("animal_range.png", "animal_range_RF_gamma.png", "animal_range_RR_ft.png"):
        with open(f"{d}/variants/{r['id']}/figures/{f}", "rb") as png:
            assert png.read(8) == b"\x89PNG\r\n\x1a\n", f
PY

# The cockroach convention (equation 46) with the synthetic history: the supported variant again
# (the same id, so the same seed and the same run), its angles 90 deg apart, the same shortfalls.
csv_file="$root/tests/data/animal/synthetic_walk_cockroach_convention.csv"
"$exe" study run scenarios/studies/cockroach_vs_robot.yaml --out "$tmp/roach_study" --jobs 1 --quiet --variants 1 \
  --set walking.duration=4s --set walking.settle=1.2s \
  --set "output.animal_comparison={convention: cockroach, animal_csv: $csv_file}" || fail "cockroach-convention variant exited $?"
sup_id=$(python3 -c "import csv,sys; print([r['id'] for r in csv.DictReader(open(sys.argv[1])) if r['walking.mode']=='supported'][0])" "$tmp/study/summary.csv")
[ -d "$tmp/roach_study/variants/$sup_id" ] || fail "the supported variant has another id: $(ls "$tmp/roach_study/variants")"
ln -s "$tmp/roach_study/variants/$sup_id" "$tmp/roach"
python3 - "$tmp/roach" "$tmp/study/variants/$sup_id" <<'PY' || fail "cockroach convention table"
import csv, sys
roach = {t["joint"]: t for t in csv.DictReader(open(f"{sys.argv[1]}/animal_range.csv"))}
engine = {t["joint"]: t for t in csv.DictReader(open(f"{sys.argv[2]}/animal_range.csv"))}
assert roach["RF.cf"]["convention"] == "cockroach"
assert (float(roach["RF.cf"]["animal_min_deg"]), float(roach["RF.cf"]["animal_max_deg"])) == (120, 160), roach["RF.cf"]
assert (float(roach["RF.ft"]["animal_min_deg"]), float(roach["RF.ft"]["animal_max_deg"])) == (-105, -45), roach["RF.ft"]
for j, t in roach.items():
    # The same run as the study's supported variant: the same angles 90 deg apart, the same shortfalls.
    for k in ("short_low_deg", "short_high_deg", "coverage"):
        assert abs(float(t[k]) - float(engine[j][k])) < 1e-6, (j, k, t[k], engine[j][k])
    shift = {"cf": 90, "ft": -90}.get(j.split(".")[1], 0)
    assert abs(float(t["measured_min_deg"]) - float(engine[j]["measured_min_deg"]) - shift) < 1e-6, (j, t)
PY
grep -q "animal_range.csv\|short of the animal range" "$tmp/roach/report.md" || fail "report.md does not show the animal comparison"
[ -s "$tmp/roach/figures/animal_range_RF_cf.png" ] || fail "no RF.cf range figure in the cockroach-convention run"

# Bad input: a ROM set the robot file lacks, and a bad animal file, exit 2 at the key / the file's line.
set +e
err=$("$exe" run scenarios/supported_walking.yaml --out "$tmp/bad1" --set "output.animal_comparison={rom: animl}" 2>&1); rc=$?
set -e
[ "$rc" -eq 2 ] || fail "unknown ROM set: exit $rc, expected 2: $err"
grep -q "'output.animal_comparison.rom': the robot file has no ROM set 'animl'" <<<"$err" || fail "unknown ROM set message: $err"
[ ! -e "$tmp/bad1" ] || fail "a run folder was made for bad input"
printf 't_s,RF.cf\n0,120\n0.1,oops\n' > "$tmp/bad.csv"
set +e
err=$("$exe" validate scenarios/supported_walking.yaml --set "output.animal_comparison={animal_csv: $tmp/bad.csv}" 2>&1); rc=$?
set -e
[ "$rc" -eq 2 ] || fail "bad animal CSV: exit $rc, expected 2: $err"
grep -q "$tmp/bad.csv:3:5: error: 'oops' is not a finite number" <<<"$err" || fail "bad animal CSV message: $err"
echo "cockroach_vs_robot: the study (2 variants, short) and its table by hand, the cockroach convention, bad input"
