#!/usr/bin/env bash
# The seam and control libraries link without Bullet: the executable built from them alone
# ($1) neither needs a Bullet library nor holds a Bullet symbol (bt<Name>, e.g. btVector3). The
# engine's CLI ($2), which does link Bullet, must show both, or this check could never fail.
set -euo pipefail
seam_exe=$1
cli=$2
bullet_symbols() { nm -C "$1" | grep -cE '(^|[^A-Za-z0-9_])bt[A-Z][A-Za-z0-9]+::' || true; }
bullet_needed() { readelf -d "$1" | grep NEEDED | grep -ci bullet || true; }
if [ "$(bullet_needed "$cli")" -eq 0 ] || [ "$(bullet_symbols "$cli")" -eq 0 ]; then
  echo "FAIL: the check finds no Bullet in $cli, which links it; the check itself is broken"
  exit 1
fi
needed=$(bullet_needed "$seam_exe")
symbols=$(bullet_symbols "$seam_exe")
if [ "$needed" -ne 0 ] || [ "$symbols" -ne 0 ]; then
  echo "FAIL: $seam_exe links Bullet ($needed Bullet libraries needed, $symbols Bullet symbols):"
  readelf -d "$seam_exe" | grep NEEDED | grep -i bullet || true
  nm -C "$seam_exe" | grep -E '(^|[^A-Za-z0-9_])bt[A-Z][A-Za-z0-9]+::' | head -5 || true
  exit 1
fi
echo "ok: $(basename "$seam_exe") links no Bullet (the CLI: $(bullet_needed "$cli") Bullet libraries, $(bullet_symbols "$cli") symbols)"
