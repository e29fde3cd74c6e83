#!/usr/bin/env bash
# `blaberus export gltf`: the README's block run as written (a short shipped walking run exported
# with the ground and the foot paths, checked by the Khronos glTF validator: 0 errors); the step
# terrain as a mesh; a window of an air-walking run; the validator rejects a broken file (so
# "0 errors" means something); bad input exits 2 naming what is wrong and leaves no file.
source "$(dirname "$0")/lib/preamble.bash" "$@"
source "$(dirname "$0")/lib/readme_block.bash"
validate="$root/engine/web/validate-gltf.mjs"
[ -d "$root/engine/web/node_modules/gltf-validator" ] ||
  fail "the glTF validator is not installed (no engine/web/node_modules/gltf-validator): run bash engine/tools/install-web.sh (engine/tools/install-packages.sh and .ci/run do)"
command -v node >/dev/null || fail "node is not installed (apt-get install nodejs npm)"

# The README's block, as written, in a copy of the shipped data with the binary under test.
block=$(readme_block 'glTF export: `blaberus export gltf`')
[ -n "$block" ] || fail "the README has no block under '### glTF export: \`blaberus export gltf\`'"
grep -q "export gltf" <<<"$block" || fail "the README's glTF block does not run export gltf"
work="$tmp/work"
readme_run_block_with_web "$block" "$work" ||
  fail "the README's glTF block failed: $(tail -n 20 "$work/block.out")"
grep -q "gltf_walk.glb: 0 errors" "$work/block.out" || fail "the README's block: validator report: $(tail -n 5 "$work/block.out")"
run="$work/output/gltf_walk"
glb="$work/output/gltf_walk.glb"
[ -s "$glb" ] || fail "the README's block wrote no $glb"

# The JSON chunk of a .glb, for the checks below.
glb_json() { python3 -c 'import json,struct,sys; d=open(sys.argv[1],"rb").read(); assert d[:4]==b"glTF"; n=struct.unpack("<I",d[12:16])[0]; print(d[20:20+n].decode())' "$1"; }
glb_json "$glb" >"$tmp/walk.json"
python3 - "$tmp/walk.json" <<'PY' || fail "the exported document"
import json, sys
d = json.load(open(sys.argv[1]))
names = {n.get("name") for n in d["nodes"]}
for n in ["world", "body", "ground", "foot_paths", "RF", "RF_gamma", "RF_ft", "RF_femur", "RF_foot", "LR_beta", "LR_foot", "LF_foot_path"]:
    assert n in names, n
assert not d.get("extensionsUsed") and not d.get("extensionsRequired"), "extensions"
(anim,) = d["animations"]
targets = {(c["target"]["node"], c["target"]["path"]) for c in anim["channels"]}
assert len(targets) == 24 + 2, len(targets)  # Robot V's 24 joints, the body's translation and rotation
PY

# The step terrain: --ground draws the step (1 in high), not a plane.
"$exe" run scenarios/step_obstacle.yaml --out "$tmp/step" --set walking.duration=1s --set walking.settle=0.5s --set render=null --quiet
out="$("$exe" export gltf "$tmp/step" -o "$tmp/step.glb" --ground)"
grep -q "the run's terrain: " <<<"$out" || fail "step terrain: $out"
node "$validate" "$tmp/step.glb" >"$tmp/v.txt" || fail "the validator rejected the step export: $(cat "$tmp/v.txt")"
glb_json "$tmp/step.glb" >"$tmp/step.json"
python3 - "$tmp/step.json" <<'PY' || fail "the step terrain mesh"
import json, sys
d = json.load(open(sys.argv[1]))
g = next(n for n in d["nodes"] if n.get("name") == "ground")
pos = d["accessors"][d["meshes"][g["mesh"]]["primitives"][0]["attributes"]["POSITION"]]
rise = pos["max"][2] - pos["min"][2]
assert abs(rise - 0.0254) < 1e-4, rise
PY

# A window of an air-walking run (another shipped scenario).
"$exe" run scenarios/air_walking_tripod.yaml --out "$tmp/air" --set walking.duration=1.5s --set walking.settle=0.5s --set render=null --quiet
"$exe" export gltf "$tmp/air" -o "$tmp/air.glb" --from 0.5s --to 1.2s --foot-paths >/dev/null
node "$validate" "$tmp/air.glb" >"$tmp/v.txt" || fail "the validator rejected the air export: $(cat "$tmp/v.txt")"
grep -q ": 0 errors" "$tmp/v.txt" || fail "air export report: $(cat "$tmp/v.txt")"

# The validator finds errors: a file whose binary chunk is cut short.
python3 -c 'import sys; d=open(sys.argv[1],"rb").read(); open(sys.argv[2],"wb").write(d[:len(d)//2])' "$glb" "$tmp/cut.glb"
set +e; node "$validate" "$tmp/cut.glb" >"$tmp/v.txt" 2>&1; rc=$?; set -e
[ "$rc" -eq 1 ] || fail "the validator passed a cut file (exit $rc): $(cat "$tmp/v.txt")"

# Bad input: exit 2, a message naming the problem, no output file and no .partial.
expect2() {
  local what="$1" pattern="$2"; shift 2
  rm -f "$tmp/bad.glb" "$tmp/bad.glb.partial"
  set +e; msg="$("$@" 2>&1)"; rc=$?; set -e
  [ "$rc" -eq 2 ] || fail "$what: expected exit 2, got $rc: $msg"
  grep -q -- "$pattern" <<<"$msg" || fail "$what: message lacks '$pattern': $msg"
  [ ! -e "$tmp/bad.glb" ] && [ ! -e "$tmp/bad.glb.partial" ] || fail "$what: left an output file"
}
cd "$work"  # the run's manifest names its scenario relative to here
expect2 "no folder" "no run folder" "$exe" export gltf "$tmp/nothing" -o "$tmp/bad.glb"
mkdir -p "$tmp/empty"
expect2 "not a run" "empty/manifest.json: error: no manifest.json" "$exe" export gltf "$tmp/empty" -o "$tmp/bad.glb"
variant() { rm -rf "$tmp/$1"; cp -r "$run" "$tmp/$1"; }
variant running; sed -i 's/"status": *"complete"/"status": "running"/' "$tmp/running/manifest.json"
expect2 "unfinished run" "not finished (status 'running')" "$exe" export gltf "$tmp/running" -o "$tmp/bad.glb"
variant nosignals; rm "$tmp/nosignals/signals.csv"
expect2 "no signals" "no signals.csv" "$exe" export gltf "$tmp/nosignals" -o "$tmp/bad.glb"
drop_columns() {  # drop the CSV columns whose header starts with $2 (a regex)
  python3 - "$1" "$2" <<'PY'
import csv, re, sys
rows = list(csv.reader(open(sys.argv[1])))
keep = [i for i, h in enumerate(rows[0]) if not re.match(sys.argv[2], h)]
with open(sys.argv[1], "w", newline="") as f:
    csv.writer(f, lineterminator="\n").writerows([[r[i] for i in keep] for r in rows])
PY
}
variant nocf; drop_columns "$tmp/nocf/signals.csv" 'joint\.RF\.cf\.q '
expect2 "a joint not recorded" "records no joint.RF.cf.q" "$exe" export gltf "$tmp/nocf" -o "$tmp/bad.glb"
variant nofeet; drop_columns "$tmp/nofeet/signals.csv" 'leg\.[A-Z]+\.foot\.'
"$exe" export gltf "$tmp/nofeet" -o "$tmp/nofeet.glb" >/dev/null || fail "a run without foot signals exports without --foot-paths"
expect2 "foot paths without feet" "needs leg.RF.foot.x" "$exe" export gltf "$tmp/nofeet" -o "$tmp/bad.glb" --foot-paths
expect2 "time outside" "'--from': time 5 s is outside the run" "$exe" export gltf "$run" -o "$tmp/bad.glb" --from 5s
expect2 "empty window" "is empty" "$exe" export gltf "$run" -o "$tmp/bad.glb" --from 1s --to 0.5s
expect2 "no unit" "has no unit" "$exe" export gltf "$run" -o "$tmp/bad.glb" --to 1
echo "ok"
