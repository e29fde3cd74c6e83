#!/usr/bin/env bash
# `blaberus plot RUN --signal GLOB` draws recorded signals of a finished run again: the README's
# example on a run of a shipped scenario; one panel per unit, never two units on one axis; angles
# in degrees and pressures in kPa by default, --unit to choose; the scenario's name in the title;
# --title, --size, --dpi.
source "$(dirname "$0")/lib/preamble.bash" "$@"
png_size() { python3 -c 'import struct,sys; d=open(sys.argv[1],"rb").read(24); assert d[:8]==b"\x89PNG\r\n\x1a\n", "not a PNG"; print(*struct.unpack(">II", d[16:24]))' "$1"; }
desc() { python3 -c 'import re,sys; s=open(sys.argv[1]).read(); print(re.search(r"<title>(.*?)</title>\s*<desc>(.*?)</desc>", s, re.S).group(1)); print(re.search(r"<desc>(.*?)</desc>", s, re.S).group(1))' "$1"; }

"$exe" run scenarios/gait_tripod.yaml --set gait.duration=1.2s --out "$tmp/run" --quiet
out="$("$exe" plot "$tmp/run" --signal 'joint.RF.*.q')"
grep -q "5 signal(s) drawn in 1 panel(s)" <<<"$out" || fail "expected the five RF joint angles: $out"
[ -s "$tmp/run/figures/plot_joint.RF._.q.png" ] || fail "no PNG: $(ls -R "$tmp/run")"
[ "$(png_size "$tmp/run/figures/plot_joint.RF._.q.png")" = "1000 750" ] || fail "default size"
d="$(desc "$tmp/run/figures/plot_joint.RF._.q.svg")"
grep -q "^gait_tripod: joint.RF.\*.q$" <<<"$d" || fail "title should name the scenario: $d"
grep -q "y: angle \[deg\]" <<<"$d" || fail "angles should be drawn in degrees: $d"
set +e; o="$("$exe" plot "$tmp/run" --signal 'leg.XX.*' 2>&1)"; rc=$?; set -e
[ "$rc" -eq 2 ] || fail "no match should be exit 2, got $rc: $o"

# Angles and foot positions together: two panels, one unit each; --unit rad; --title/--size/--dpi.
"$exe" plot "$tmp/run" --signal 'joint.RF.cf.q' --signal 'leg.RF.foot.x' --unit rad --title "RF femur" \
  --size 640x480 --dpi 200 -o "$tmp/two" >/dev/null
d="$(desc "$tmp/two.svg")"
grep -q "^RF femur$" <<<"$d" || fail "--title: $d"
[ "$(grep -c '^Panel' <<<"$d")" -eq 2 ] || fail "expected two panels: $d"
grep -q "Panel 1: x: time \[s\]; y: angle \[rad\]; series: joint.RF.cf.q" <<<"$d" || fail "panel 1 in rad: $d"
grep -q "Panel 2: x: time \[s\]; y: length \[in\]; series: leg.RF.foot.x" <<<"$d" || fail "panel 2 in inches: $d"
if grep -E "y: [^;]*\[[^]]*,[^]]*\]" <<<"$d"; then fail "two units on one axis"; fi
[ "$(png_size "$tmp/two.png")" = "1280 960" ] || fail "--size 640x480 at --dpi 200 should be 1280x960, got $(png_size "$tmp/two.png")"
# A unit no drawn signal has, an unknown unit, a bad size: exit 2.
for bad in "--unit psi" "--unit furlong" "--size big" "--dpi 5"; do
  set +e; o="$("$exe" plot "$tmp/run" --signal 'joint.RF.cf.q' $bad -o "$tmp/bad" 2>&1)"; rc=$?; set -e
  [ "$rc" -eq 2 ] || fail "$bad: expected exit 2, got $rc: $o"
done
[ ! -e "$tmp/bad.png" ] || fail "a refused plot wrote a figure"
echo "plot_command: all checks passed"
