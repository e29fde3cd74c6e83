#!/usr/bin/env bash
# Every figure the shipped scenarios draw, checked for units, legends and text size
# (tests/cli/figure_audit.py says how).
set -euo pipefail
exec python3 "$(dirname "$0")/figure_audit.py" "$1" "$2"
