#!/usr/bin/env bash
# report.html in headless chromium (Debian's, driven by puppeteer-core; no flag that loosens file
# access): the README's "Watching a run" block as written (a short shipped walking run, its page
# opened from disk, seeked to two times: no console error or failed load, the robot drawn, the
# poses different); a study's page with its variants side by side, one script for the whole
# study folder; a page whose script is missing says how to get it; `export html` writes a run's
# page again and refuses what is not a run folder (exit 2).
source "$(dirname "$0")/lib/preamble.bash" "$@"
source "$(dirname "$0")/lib/readme_block.bash"
check="$root/engine/web/check-report.mjs"
[ -d "$root/engine/web/node_modules/puppeteer-core" ] && [ -s "$root/engine/web/dist/blaberus-replay.js" ] ||
  fail "engine/web is not installed (no node_modules/puppeteer-core or dist/blaberus-replay.js): run bash engine/tools/install-web.sh (install-packages.sh and .ci/run do)"
command -v chromium >/dev/null || fail "chromium is not installed (apt-get install chromium)"

# The README's block, as written, in a copy of the shipped data with the binary under test.
block=$(readme_block 'Watching a run: `report.html`')
[ -n "$block" ] || fail "the README has no block under '### Watching a run: \`report.html\`'"
work="$tmp/work"
readme_run_block_with_web "$block" "$work" ||
  fail "the README's report.html block failed: $(tail -n 20 "$work/block.out")"
run="$work/output/watch"
python3 - "$work/block.out" <<'PY' || fail "the README block's measurements: $(tail -n 3 "$work/block.out")"
import json, sys
line = [l for l in open(sys.argv[1]) if l.startswith("{")][-1]
m = json.loads(line)
assert m["errors"] == 0, m
assert len(m["covered"]) == 2 and min(m["covered"]) > 0.01, m   # the robot is drawn at both times
assert m["changed"] > 0.002, m                                  # and the two poses differ
assert min(m["canvas"]) > 0.05 and m["canvas_changed"] > 0.002, m  # the visible canvas too
assert 1.9 < m["end"] <= 2.0, m
PY
for t in 0.5 1.5; do
  [ "$(head -c 8 "$run/screenshots/replay_${t}s.png" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] || fail "no PNG screenshot at $t s"
done
python3 - "$run/report.html" <<'PY' || fail "the ground walking page's default plots"
import json, re, sys
page = open(sys.argv[1]).read()
data = json.loads(re.search(r'<script type="application/json" id="blaberus-replay-data">(.*?)</script>', page, re.S).group(1))
assert [s["name"] for s in data["signals"]] == ["body.z", "joint.RF.ft.q"], [s["name"] for s in data["signals"]]
PY
cmp -s "$run/blaberus-replay.js" "$root/engine/web/dist/blaberus-replay.js" || fail "the run folder's script is not a copy of engine/web/dist's"
grep -q '<script src="blaberus-replay.js"></script>' "$run/report.html" || fail "the run's page does not load the script beside it"

# A study: one copy of the script in the study folder, the variants' pages load it, and the
# study's page shows the variants' replays side by side under its own clock.
cat >"$tmp/pair.yaml" <<YAML
schema_version: 1
name: replay_pair
task: study
study:
  base: $root/scenarios/ground_walking_tripod.yaml
  set: {render: null, walking.duration: 1.5 s, walking.settle: 0.5 s}
  vary:
    - {key: gait.tripod.period, values: [1.0 s, 1.2 s]}
  metrics: [min body height]
YAML
"$exe" study run "$tmp/pair.yaml" --out "$tmp/study" --jobs 2 --quiet || fail "the two-variant study exited $?"
[ -s "$tmp/study/blaberus-replay.js" ] || fail "the study folder has no blaberus-replay.js"
n=0
for v in "$tmp/study"/variants/*/; do
  n=$((n + 1))
  [ ! -e "$v/blaberus-replay.js" ] || fail "variant $v has its own copy of the script"
  grep -q '<script src="../../blaberus-replay.js"></script>' "$v/report.html" || fail "variant $v's page does not load the study's script"
done
[ "$n" = 2 ] || fail "the study made $n variant folders"
grep -q '"kind":"study"' "$tmp/study/report.html" || fail "the study's page holds no variant list"
out=$(node "$check" "$tmp/study/report.html" --times 0.4,1.2 --study) || fail "the study's page in chromium: $out"
python3 -c 'import json,sys; m=json.loads(sys.argv[1]); assert m["errors"]==0 and min(m["covered"])>0.01 and m["changed"]>0.002 and m["canvas_changed"]>0.002, m' "$out" ||
  fail "the study's page: $out"

# No script (engine/web not installed): the page says how to get it, the run still completes.
BLABERUS_REPLAY_SCRIPT="$tmp/none.js" "$exe" run scenarios/workspace_front.yaml --out "$tmp/noscript" \
  --set workspace.samples_per_joint=3 --quiet 2>"$tmp/noscript.err" || fail "a run without the replay script exited $?"
grep -q "install-web.sh" "$tmp/noscript.err" || fail "no warning about the missing script: $(cat "$tmp/noscript.err")"
grep -q "install-web.sh" "$tmp/noscript/report.html" || fail "the page without its script does not say how to get it"
[ ! -e "$tmp/noscript/blaberus-replay.js" ] || fail "a script appeared from nowhere"

# export html: the page again (same content), and bad input.
cp "$run/report.html" "$tmp/before.html"
rm "$run/report.html"
out=$("$exe" export html "$run") || fail "export html exited $?"
grep -q "report.html: with the 3-D replay" <<<"$out" || fail "export html: $out"
cmp -s "$tmp/before.html" "$run/report.html" || fail "export html wrote another page than the run did"
set +e
err=$("$exe" export html "$tmp/missing" 2>&1); rc=$?
[ $rc = 2 ] && grep -q "no run folder here" <<<"$err" || fail "export html of a missing folder: exit $rc: $err"
mkdir "$tmp/empty"
err=$("$exe" export html "$tmp/empty" 2>&1); rc=$?
[ $rc = 2 ] && grep -q "report.md" <<<"$err" || fail "export html of a folder without report.md: exit $rc: $err"
set -e
echo "ok"
