#!/usr/bin/env bash
# `blaberus render`, `meshes generate` and `export urdf` from the command line: a pose renders
# to a PNG of the asked size, two robot files side by side, a finished run re-renders from its
# recorded signals, a scenario's render block writes snapshots and a contact sheet, bad meshes
# and bad arguments exit 2 naming what is wrong.
set -euo pipefail
exe="$1"; root="$2"
cd "$root"
tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
png_size() { python3 -c 'import struct,sys; d=open(sys.argv[1],"rb").read(24); assert d[:8]==b"\x89PNG\r\n\x1a\n", "not a PNG"; print(*struct.unpack(">II", d[16:24]))' "$1"; }

# A pose, and the shipped example poses.
"$exe" render --robot scenarios/robots/robot5.yaml --pose scenarios/poses/standing.yaml --view iso -o "$tmp/pose.png" --width 320 --height 200 >/dev/null
[ "$(png_size "$tmp/pose.png")" = "320 200" ] || fail "pose.png size: $(png_size "$tmp/pose.png")"
"$exe" render --pose scenarios/poses/zero.yaml --view top -o "$tmp/zero.png" --width 160 --height 120 --supersample 1 >/dev/null
[ "$(png_size "$tmp/zero.png")" = "160 120" ] || fail "zero.png size"

# Two robot files side by side (gap 8 px).
"$exe" render --robot scenarios/robots/robot5.yaml --robot scenarios/robots/robot3.yaml \
  --pose scenarios/poses/zero.yaml --view top -o "$tmp/cmp.png" --width 200 --height 150 >/dev/null
[ "$(png_size "$tmp/cmp.png")" = "408 150" ] || fail "side by side size: $(png_size "$tmp/cmp.png")"

# Bad input: exit 2 and a message that names the problem.
expect2() {
  local what="$1" pattern="$2"; shift 2
  set +e; out="$("$@" 2>&1)"; rc=$?; set -e
  [ "$rc" -eq 2 ] || fail "$what: expected exit 2, got $rc: $out"
  grep -q -- "$pattern" <<<"$out" || fail "$what: message lacks '$pattern': $out"
}
cat >"$tmp/badmesh.yaml" <<YAML
extends: $root/scenarios/robots/robot5.yaml
meshes:
  legs:
    middle:
      tibia: {file: missing_tibia.stl}
YAML
expect2 "missing mesh" "missing_tibia.stl" "$exe" render --robot "$tmp/badmesh.yaml" -o "$tmp/x.png"
expect2 "missing mesh names the segment" "middle.tibia" "$exe" export urdf --robot "$tmp/badmesh.yaml" -o "$tmp/x.urdf"
printf 'garbage' >"$tmp/garbage.stl"
sed "s|missing_tibia.stl|$tmp/garbage.stl|" "$tmp/badmesh.yaml" >"$tmp/badmesh2.yaml"
expect2 "unreadable mesh" "garbage.stl" "$exe" render --robot "$tmp/badmesh2.yaml" -o "$tmp/x.png"
expect2 "unknown view" "unknown view 'sideways'" "$exe" render --view sideways -o "$tmp/x.png"
# The option is named as the user typed it, not as a scenario key (no '--view.views').
expect2 "unknown view, exact" "--view: error: unknown view 'sideways'" "$exe" render --view sideways -o "$tmp/x.png"
printf 'schema_version: 1\nlegs:\n  RF: {knee: 10 deg}\n' >"$tmp/badpose.yaml"
expect2 "bad pose" "no joint 'knee'" "$exe" render --pose "$tmp/badpose.yaml" -o "$tmp/x.png"
[ ! -e "$tmp/x.png" ] || fail "a failed render wrote its output"

# meshes generate: the body and every segment of the three leg types.
"$exe" meshes generate --robot scenarios/robots/robot5.yaml -o "$tmp/meshes" --format stl >/dev/null
[ "$(ls "$tmp/meshes" | wc -l)" -eq 17 ] || fail "expected 17 meshes, got $(ls "$tmp/meshes")"
for f in "$tmp"/meshes/*; do
  cmp -s "$f" "meshes/robot5/$(basename "$f")" || fail "committed meshes/robot5/$(basename "$f") differs from the generator"
done
# Robot III-like differs only in its front coxa I (along the lateral axis).
"$exe" meshes generate --robot scenarios/robots/robot3.yaml -o "$tmp/meshes3" >/dev/null
cmp -s "$tmp/meshes3/front_coxa_I.stl" meshes/robot3/front_coxa_I.stl || fail "meshes/robot3/front_coxa_I.stl differs from the generator"

# export urdf, checked by urdfdom.
"$exe" export urdf --robot scenarios/robots/robot5.yaml -o "$tmp/robot5.urdf" >/dev/null
check_urdf "$tmp/robot5.urdf" >"$tmp/check.txt" || fail "check_urdf rejected the export: $(cat "$tmp/check.txt")"
grep -q "root Link: base_link has 6 child(ren)" "$tmp/check.txt" || fail "URDF tree: $(cat "$tmp/check.txt")"

# A finished run re-rendered from its recorded signals: a run of a shipped scenario. Without
# --robot the manifest's scenario file gives the robot.
run="$tmp/run"
"$exe" run scenarios/air_walking_tripod.yaml --set walking.duration=1.5s --set walking.settle=0.5s --set 'render.at=[]' \
  --out "$run" --quiet
"$exe" render "$run" --at 1.2s --view side --width 200 --height 150 >/dev/null
[ "$(png_size "$run/snapshots/render_side_1.200s.png")" = "200 150" ] || fail "run re-render missing"
"$exe" render "$run" --at 0.5s --view iso --robot scenarios/robots/robot5.yaml -o "$tmp/run_iso.png" --width 200 --height 150 >/dev/null
[ -s "$tmp/run_iso.png" ] || fail "run re-render with --robot missing"
expect2 "time outside the run" "outside the run" "$exe" render "$run" --at 5s
mkdir -p "$tmp/norun"; printf 'time [s],x [m]\n0,1\n' >"$tmp/norun/signals.csv"
expect2 "run without joint angles" "records no joint angles" "$exe" render "$tmp/norun" --at 0s --robot scenarios/robots/robot5.yaml

# A scenario's render block: snapshots, a contact sheet per view, the manifest and the report.
"$exe" run scenarios/render_workspace_front.yaml --out "$tmp/wr" --set workspace.samples_per_joint=3 \
  --set render.every=250ms --set render.width=160 --set render.height=100 --quiet
for f in snapshots/iso_0.000s.png snapshots/side_0.500s.png snapshots/iso_1.000s.png snapshots/seq_iso_0004.png \
         snapshots/seq_side_0000.png snapshots/contact_sheet_iso.png snapshots/contact_sheet_side.png; do
  [ -s "$tmp/wr/$f" ] || fail "scenario render: missing $f"
done
[ ! -e "$tmp/wr/snapshots/seq_iso_0005.png" ] || fail "sequence has a frame past the end"
python3 - "$tmp/wr" <<'PY'
import json, sys, shutil
d = sys.argv[1]
m = json.load(open(d + "/manifest.json"))
s = m["snapshots"]
assert m["status"] == "complete"
assert len(s["frames"]) == 2 * (3 + 5), s["frames"]
assert s["contact_sheets"] == ["snapshots/contact_sheet_iso.png", "snapshots/contact_sheet_side.png"], s
# ffmpeg is one of the packages the project installs: the sequences' videos are always made,
# 5 frames each, and no .partial is left.
import subprocess, os
assert shutil.which("ffmpeg"), "ffmpeg is not installed (engine/tools/install-packages.sh installs it)"
assert s["videos"] == ["snapshots/iso.mp4", "snapshots/side.mp4"], s
assert s.get("video_note", "") == "", s
for v in s["videos"]:
    n = subprocess.run(["ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries", "stream=nb_read_frames",
                        "-of", "csv=p=0", d + "/" + v], capture_output=True, text=True, check=True).stdout.strip()
    assert n == "5", (v, n)
assert not [f for f in os.listdir(d + "/snapshots") if f.endswith(".partial")], os.listdir(d + "/snapshots")
assert "snapshots/contact_sheet_iso.png" in open(d + "/report.md").read()
PY
# A render block with an unknown view is refused before any run folder exists.
expect2 "scenario with a bad view" "unknown view 'isometric'" "$exe" run scenarios/render_workspace_front.yaml --out "$tmp/wr2" --set 'render.views=[isometric]'
[ ! -e "$tmp/wr2" ] || fail "a refused scenario made its run folder"
echo ok
