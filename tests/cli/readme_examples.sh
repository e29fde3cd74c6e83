#!/usr/bin/env bash
# Every command of the README's Examples block, as written, and the Commands table's forms
# against each command's --help (tests/cli/readme_examples.py says how).
set -euo pipefail
exec python3 "$(dirname "$0")/readme_examples.py" "$1" "$2"
