# Sourced first by tests/cli/*.sh with the script's arguments (the blaberus binary, the source
# root): strict mode, $exe and $root, the working directory at the root, a scratch folder $tmp
# removed on exit, and fail().
set -euo pipefail
exe="$1"
root="$2"
cd "$root"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
