#!/usr/bin/env bash
# The Quick start's first command: install missing packages, build the engine (Release), and run
# the default scenario. Results go to a new folder under output/.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
cd "$root"
bash engine/tools/install-packages.sh
cmake --workflow --preset release
./build/release/blaberus run scenarios/air_walking_tripod.yaml "$@"
