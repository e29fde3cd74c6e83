#!/usr/bin/env bash
# `blaberus plot RUN --signal GLOB` draws recorded signals of a finished run again.
set -euo pipefail
exe="$1"
tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
mkdir -p "$tmp/run"
{
  echo "time [s],leg.RF.alpha.q [rad],leg.RF.beta.q [rad],leg.RM.beta.q [rad]"
  for i in $(seq 0 50); do echo "$i,$(( i % 7 )),$(( i % 5 )),$(( i % 3 ))"; done
} > "$tmp/run/signals.csv"
out="$("$exe" plot "$tmp/run" --signal 'leg.RF.*.q')"
grep -q "2 signal(s) drawn" <<<"$out" || fail "expected the two RF signals: $out"
[ -s "$tmp/run/figures/plot_leg.RF._.q.png" ] || fail "no PNG: $(ls -R "$tmp/run")"
sig="$(head -c 8 "$tmp/run/figures/plot_leg.RF._.q.png" | od -An -c)"; grep -q "P   N   G" <<<"$sig" || fail "not a PNG: $sig"
set +e; o="$("$exe" plot "$tmp/run" --signal 'leg.XX.*' 2>&1)"; rc=$?; set -e
[ "$rc" -eq 2 ] || fail "no match should be exit 2, got $rc: $o"
echo "plot_command: all checks passed"
