#!/usr/bin/env bash
# `blaberus plot RUN --signal GLOB` draws recorded signals of a finished run again: the README's
# example on a run of a shipped scenario.
set -euo pipefail
exe="$1"
root="$2"
cd "$root"
tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
"$exe" run scenarios/gait_tripod.yaml --set gait.duration=1.2s --out "$tmp/run" --quiet
out="$("$exe" plot "$tmp/run" --signal 'joint.RF.*.q')"
grep -q "5 signal(s) drawn" <<<"$out" || fail "expected the five RF joint angles: $out"
[ -s "$tmp/run/figures/plot_joint.RF._.q.png" ] || fail "no PNG: $(ls -R "$tmp/run")"
sig="$(head -c 8 "$tmp/run/figures/plot_joint.RF._.q.png" | od -An -c)"; grep -q "P   N   G" <<<"$sig" || fail "not a PNG: $sig"
set +e; o="$("$exe" plot "$tmp/run" --signal 'leg.XX.*' 2>&1)"; rc=$?; set -e
[ "$rc" -eq 2 ] || fail "no match should be exit 2, got $rc: $o"
echo "plot_command: all checks passed"
