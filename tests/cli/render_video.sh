#!/usr/bin/env bash
# `blaberus render RUN --video`: the README's block as written, then a short ground walking run
# made into videos checked with ffprobe (duration, frame count, size, H.264 yuv420p) for the
# frame rate, the speed and --from/--to; frames differ as the robot moves (two frames decoded
# by ffmpeg, compared pixel by pixel); the time stamp is drawn in the top-left corner; bad
# options, times and run folders are exit 2 and a missing or failing ffmpeg exit 1, each
# leaving no file (and no .partial) behind. ffmpeg is a package the project installs: without
# it this test fails, it does not skip.
source "$(dirname "$0")/lib/preamble.bash" "$@"
source "$(dirname "$0")/lib/readme_block.bash"
command -v ffmpeg >/dev/null && command -v ffprobe >/dev/null ||
  fail "ffmpeg/ffprobe are not installed (engine/tools/install-packages.sh installs them)"

# probe FILE -> "frames width height codec pix_fmt duration"
probe() {
  ffprobe -v error -count_frames -select_streams v:0 \
    -show_entries stream=nb_read_frames,width,height,codec_name,pix_fmt:format=duration -of json "$1" |
    python3 -c 'import json,sys; j=json.load(sys.stdin); s=j["streams"][0]
print(s["nb_read_frames"], s["width"], s["height"], s["codec_name"], s["pix_fmt"], j["format"]["duration"])'
}
# check_video FILE FRAMES WIDTH HEIGHT SECONDS: frames within 1, duration within one frame
check_video() {
  local f="$1" want_n="$2" want_w="$3" want_h="$4" want_s="$5"
  read -r n w h codec pix dur < <(probe "$f")
  python3 - "$n" "$w" "$h" "$codec" "$pix" "$dur" "$want_n" "$want_w" "$want_h" "$want_s" "$f" <<'PY' || fail "$f: $(probe "$f")"
import sys
n, w, h, codec, pix, dur, wn, ww, wh, ws, f = sys.argv[1:]
ok = abs(int(n) - int(wn)) <= 1 and (w, h) == (ww, wh) and codec == "h264" and pix == "yuv420p"
ok = ok and abs(float(dur) - float(ws)) <= 1.01 * float(ws) / int(wn)
if not ok:
    sys.exit(f"{f}: {n} frames {w}x{h} {codec} {pix} {dur} s; expected {wn} frames {ww}x{wh} h264 yuv420p {ws} s")
PY
}
# frame FILE INDEX OUT: one decoded frame as raw RGB
frame() { ffmpeg -v error -y -i "$1" -vf "select=eq(n\,$2)" -frames:v 1 -f rawvideo -pix_fmt rgb24 "$3"; }
# pixel_diff A B WIDTH [x0 y0 x1 y1]: mean absolute difference per channel (0-255) and the
# fraction of pixels that differ by more than 24 in a channel, inside the box (default: all)
pixel_diff() {
  python3 - "$@" <<'PY'
import sys
a, b = open(sys.argv[1], "rb").read(), open(sys.argv[2], "rb").read()
w = int(sys.argv[3]); h = len(a) // (3 * w)
assert len(a) == len(b) == 3 * w * h, (len(a), len(b))
x0, y0, x1, y1 = map(int, sys.argv[4:8]) if len(sys.argv) > 4 else (0, 0, w, h)
total = over = n = 0
for y in range(y0, y1):
    r = 3 * (y * w)
    for x in range(x0, x1):
        i = r + 3 * x
        d = [abs(a[i + c] - b[i + c]) for c in range(3)]
        total += sum(d); over += max(d) > 24; n += 1
print(f"{total / (3 * n):.3f} {over / n:.4f}")
PY
}
expect_exit() {  # expect_exit CODE PATTERN COMMAND...: exit code and a message naming the problem
  local want="$1" pattern="$2"; shift 2
  set +e; out="$("$@" 2>&1)"; rc=$?; set -e
  [ "$rc" = "$want" ] || fail "expected exit $want, got $rc: $* -> $out"
  grep -q -- "$pattern" <<<"$out" || fail "message lacks '$pattern': $* -> $out"
}
no_output() { [ ! -e "$1" ] && [ ! -e "$1.partial" ] || fail "a refused or failed video left $(ls "$1"* 2>/dev/null)"; }

# The README's block ("Videos of a run") as written, in a copy of the scenarios, with the
# binary under test as ./build/release/blaberus.
block=$(readme_block "Videos of a run")
[ -n "$block" ] || fail "the README has no 'Videos of a run' block"
readme_workspace "$tmp/w"
(cd "$tmp/w" && bash -e -c "$block") >"$tmp/readme.out" 2>&1 || fail "the README's video block failed: $(tail -20 "$tmp/readme.out")"
# 2 s logged at 100 Hz (0 to 1.99 s) at 15 fps, real time: frames at 0, 1/15, ... 1.933 s.
check_video "$tmp/w/output/walk.mp4" 30 480 360 2.0
grep -q "output/walk.mp4: 30 frames, 2.00 s at 15 fps" "$tmp/readme.out" || fail "the summary line: $(cat "$tmp/readme.out")"

# A short ground walking run (the body moves over the ground), then its videos.
run="$tmp/run"
"$exe" run scenarios/ground_walking_tripod.yaml --set walking.duration=2s --set walking.settle=0.5s --set render=null \
  --out "$run" --quiet 2>/dev/null
v=(--width 320 --height 240 --quiet)
"$exe" render "$run" --video "$tmp/iso.mp4" --fps 10 "${v[@]}" >/dev/null
check_video "$tmp/iso.mp4" 20 320 240 2.0
ls "$tmp" | grep -q partial && fail "a .partial file stayed: $(ls "$tmp")"
# Half speed over one second of the run: 2 s of video, frames 0.05 s of the run apart.
"$exe" render "$run" --video "$tmp/slow.mp4" --fps 10 --speed 0.5 --from 0.5s --to 1.5s --view side "${v[@]}" >/dev/null
check_video "$tmp/slow.mp4" 21 320 240 2.1
# Twice as fast from the top, a relative output path in a folder that does not exist yet.
(cd "$tmp" && "$exe" render "$run" --video out/fast.mp4 --fps 20 --speed 2 --view top --robot "$root/scenarios/robots/robot5.yaml" "${v[@]}" >/dev/null)
check_video "$tmp/out/fast.mp4" 20 320 240 1.0
"$exe" render "$run" --video "$tmp/follow.mp4" --fps 10 --view follow "${v[@]}" >/dev/null
check_video "$tmp/follow.mp4" 20 320 240 2.0

# Frames differ as the robot moves: the first and last frame of each view, decoded.
for view in iso follow; do
  frame "$tmp/$view.mp4" 0 "$tmp/${view}_a.rgb"
  frame "$tmp/$view.mp4" 19 "$tmp/${view}_b.rgb"
  [ "$(md5sum <"$tmp/${view}_a.rgb")" != "$(md5sum <"$tmp/${view}_b.rgb")" ] || fail "$view: frames 0 and 19 are the same"
  read -r mean frac < <(pixel_diff "$tmp/${view}_a.rgb" "$tmp/${view}_b.rgb" 320)
  # H.264 alone moves pixels by 1-2 levels; the robot moving changes many by far more.
  python3 -c "import sys; sys.exit(not ($mean > 4.0 and $frac > 0.05))" ||
    fail "$view: frames 0 and 19 hardly differ (mean $mean, fraction of pixels $frac)"
done
# Two neighbouring frames differ less than the first and the last: the motion is gradual.
frame "$tmp/iso.mp4" 18 "$tmp/iso_c.rgb"
read -r near _ < <(pixel_diff "$tmp/iso_c.rgb" "$tmp/iso_b.rgb" 320)
read -r far _ < <(pixel_diff "$tmp/iso_a.rgb" "$tmp/iso_b.rgb" 320)
python3 -c "import sys; sys.exit(not ($near < $far))" || fail "neighbouring frames differ more ($near) than the first and last ($far)"

# The time stamp: the same frame without it differs in the top-left corner only (dark text on
# the light ground: pixels far apart there, elsewhere only the encoder's noise).
"$exe" render "$run" --video "$tmp/plain.mp4" --fps 10 --no-timestamp "${v[@]}" >/dev/null
frame "$tmp/plain.mp4" 0 "$tmp/plain_a.rgb"
read -r _ corner < <(pixel_diff "$tmp/iso_a.rgb" "$tmp/plain_a.rgb" 320 0 0 160 40)
read -r _ rest < <(pixel_diff "$tmp/iso_a.rgb" "$tmp/plain_a.rgb" 320 0 60 320 240)
python3 -c "import sys; sys.exit(not ($corner > 0.01 and $rest < 0.002))" ||
  fail "time stamp: pixels changed in the corner $corner, elsewhere $rest"

# Refusals: exit 2 naming the problem, nothing written.
bad="$tmp/bad.mp4"
expect_exit 2 "no such run folder" "$exe" render "$tmp/nowhere" --video "$bad"
mkdir -p "$tmp/empty"
expect_exit 2 "no signals.csv or signals.h5" "$exe" render "$tmp/empty" --video "$bad"
cp -r "$run" "$tmp/running"
sed -i 's/"status": "complete"/"status": "running"/' "$tmp/running/manifest.json"
expect_exit 2 "has not finished" "$exe" render "$tmp/running" --video "$bad"
expect_exit 2 "^--from: error: '--from': time 5 s is outside the run" "$exe" render "$run" --video "$bad" --from 5s
expect_exit 2 "^--to: error: '--to': --to 0.5 s is not after --from 1 s" "$exe" render "$run" --video "$bad" --from 1s --to 0.5s
expect_exit 2 "'--to': '1' has no unit" "$exe" render "$run" --video "$bad" --to 1
expect_exit 2 "unknown view 'sideways'" "$exe" render "$run" --video "$bad" --view sideways
expect_exit 2 "did you mean 'follow'" "$exe" render "$run" --video "$bad" --view folow
expect_exit 2 "^--fps: error" "$exe" render "$run" --video "$bad" --fps 0
expect_exit 2 "^--speed: error" "$exe" render "$run" --video "$bad" --speed 0
expect_exit 2 "would be .* frames" "$exe" render "$run" --video "$bad" --speed 0.001 --fps 240
expect_exit 2 "is not a .mp4 file" "$exe" render "$run" --video "$tmp/bad.avi"
expect_exit 2 "a video shows a span" "$exe" render "$run" --video "$bad" --at 1s
expect_exit 2 "video needs a run folder" "$exe" render --video "$bad"
expect_exit 2 "^--fps: error: '--fps': --fps is an option of --video" "$exe" render "$run" --at 1s --fps 10 -o "$tmp/x.png"
expect_exit 2 "is an option of --video" "$exe" render "$run" --at 1s --no-timestamp -o "$tmp/x.png"
[ ! -e "$tmp/x.png" ] || fail "a refused render wrote its PNG"
no_output "$bad"; no_output "$tmp/bad.avi"

# ffmpeg missing: exit 1 (nothing wrong with the input), the message says how to install it.
expect_exit 1 "ffmpeg is not on PATH" env PATH=/nonexistent "$exe" render "$run" --video "$bad"
no_output "$bad"
# ffmpeg failing part way (it writes some output, then stops): exit 1 and nothing left.
mkdir -p "$tmp/fakebin"
cat >"$tmp/fakebin/ffmpeg" <<'SH'
#!/bin/sh
for a; do out="$a"; done
head -c 400000 >/dev/null; printf 'half a video' >"$out"; echo "fake ffmpeg: gave up" >&2; exit 3
SH
chmod +x "$tmp/fakebin/ffmpeg"
expect_exit 1 "ffmpeg" env PATH="$tmp/fakebin:$PATH" "$exe" render "$run" --video "$bad" "${v[@]}"
no_output "$bad"
echo ok
