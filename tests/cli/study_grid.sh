#!/usr/bin/env bash
# A 6-variant study over two keys (a list and a range): 6 runs, each with its own manifest, a
# 6-row summary with the chosen metrics and units, a figure per metric, each variant's timing and
# the summary's cost per variant (their medians), exit 0; a variant run
# alone with the same settings gives the same metrics; bad study input is refused before
# anything runs (exit 2, file:line:col).
source "$(dirname "$0")/lib/preamble.bash" "$@"
study=tests/data/studies/two_keys.yaml
"$exe" validate "$study" | grep -q "ok (study, 6 variants" || fail "validate does not check the study's 6 variants"
"$exe" study run "$study" --out "$tmp/s" --jobs 2 --quiet || fail "the study exited $?"
python3 - "$tmp/s" <<'PY' || fail "study folder"
import csv, json, os, sys
d = sys.argv[1]
m = json.load(open(f"{d}/manifest.json"))
assert m["status"] == "complete" and m["counts"]["complete"] == 6, m
rows = list(csv.DictReader(open(f"{d}/summary.csv")))
assert len(rows) == 6, len(rows)
assert [r["variant"] for r in rows] == [str(i) for i in range(6)]
assert {r["joint_control.gains.kp"] for r in rows} == {"4 rad^-1", "6 rad^-1", "8 rad^-1"}
assert {r["joint_control.gains.kd"] for r in rows} == {"0.1 s/rad", "0.3 s/rad"}
assert all(r["status"] == "complete" and r["exit_status"] == "0" for r in rows)
foot = [float(r["RF mean foot position error [in]"]) for r in rows]
assert len(set(foot)) == 6, foot  # the gains change the tracking
ids = {r["id"] for r in rows}
assert len(ids) == 6
medians = {}
for r in rows:
    vm = json.load(open(f"{d}/variants/{r['id']}/manifest.json"))
    assert vm["status"] == "complete", vm
    # Where the wall time went: every phase there, stepping the bulk of a walking run's task.
    t = vm["timing"]
    assert list(t) == ["load_s", "setup_s", "stepping_s", "analysis_s", "report_html_s"], t
    assert all(v >= 0 for v in t.values()) and t["stepping_s"] > 0 and t["setup_s"] > 0, t
    for k, v in t.items():
        medians.setdefault(k, []).append(v)
# The summary's cost per variant: the medians of those six.
import statistics
text = open(f"{d}/summary.md").read()
assert "## Cost per variant" in text and "median of 6 complete variant(s)" in text, text
cost = {l.split("|")[1].strip(): float(l.split("|")[2]) for l in text.split("## Cost per variant")[1].splitlines() if l.startswith("| ") and l.split("|")[2].strip()[:1].isdigit()}
assert abs(cost["stepping"] - statistics.median(medians["stepping_s"])) < 0.006, (cost, medians)
assert abs(cost["setup (gait plan, IK, plant, precharge)"] - statistics.median(medians["setup_s"])) < 0.006, cost
for f in ("RF_mean_foot_position_error.png", "RF_cf_mean__error_.png"):
    assert os.path.getsize(f"{d}/figures/{f}") > 1000, f
assert "| 5 |" in open(f"{d}/summary.md").read()
PY
# The same variant alone, from the command line its manifest records: the same metrics.
id=$(python3 -c "import csv,sys; print(list(csv.DictReader(open(sys.argv[1])))[4]['id'])" "$tmp/s/summary.csv")
mapfile -t sets < <(python3 -c "import json,sys; [print(o) for o in json.load(open(sys.argv[1]))['overrides']]" "$tmp/s/variants/$id/manifest.json")
args=()
for s in "${sets[@]}"; do args+=(--set "$s"); done
"$exe" run scenarios/air_walking_tripod.yaml "${args[@]}" --out "$tmp/alone" --quiet
python3 - "$tmp/s/variants/$id/metrics.json" "$tmp/alone/metrics.json" <<'PY' || fail "variant $id alone gives other metrics"
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:3])
for m in (a, b):
    m.pop("real-time factor")  # the one metric that is a timing
assert len(a) > 20 and a == b, [k for k in a if a[k] != b.get(k)]
PY
# Bad input, each refused with exit 2 at the study file's line and column, nothing made.
bad() {  # name, expected message, YAML lines replacing the vary list
  local name="$1" want="$2"
  sed -e "/^  vary:/,/^  metrics:/{/^  vary:/!{/^  metrics:/!d}}" -e "s|^  vary:|  vary:\n$3|" \
    -e "s|^  base: .*|  base: $root/scenarios/air_walking_tripod.yaml|" "$study" >"$tmp/.bad_$name.yaml"
  set +e
  "$exe" study run "$tmp/.bad_$name.yaml" --out "$tmp/bad_$name" >"$tmp/err" 2>&1
  local rc=$?
  set -e
  [ "$rc" -eq 2 ] || fail "$name: exit $rc, not 2: $(cat "$tmp/err")"
  grep -q "\.bad_$name.yaml:[0-9]*:[0-9]*: error" "$tmp/err" || fail "$name: no file:line:col: $(cat "$tmp/err")"
  grep -q "$want" "$tmp/err" || fail "$name: message lacks '$want': $(cat "$tmp/err")"
  [ ! -e "$tmp/bad_$name" ] || fail "$name: a study folder was made"
}
bad unknown_key "unknown" "    - {key: joint_control.gainz.kp, values: [4 rad^-1]}"
bad wrong_unit "joint_control.gains.kp" "    - {key: joint_control.gains.kp, values: [4 kg]}"
bad empty_range "empty" "    - {key: joint_control.gains.kd, range: {from: 0.3 s/rad, to: 0.1 s/rad, step: 0.1 s/rad}}"
bad too_many "max_variants" "    - {key: joint_control.gains.kd, range: {from: 0.01 s/rad, to: 2 s/rad, step: 0.01 s/rad}}"
echo "study_grid: 6 variants, 6 rows, figures, a variant alone agrees, 4 kinds of bad input refused"
