#!/usr/bin/env bash
# Installs the JavaScript tools of engine/web (the Khronos glTF validator the glTF export test
# runs) exactly as engine/web/package-lock.json pins them: `npm ci` into engine/web/node_modules
# (git-ignored). Needs node and npm (engine/tools/debian-packages.txt); run by install-packages.sh.
set -euo pipefail
web="$(cd "$(dirname "${BASH_SOURCE[0]}")/../web" && pwd)"
command -v npm >/dev/null || { echo "error: npm is not installed (apt-get install nodejs npm)" >&2; exit 1; }
# npm ci removes node_modules and installs what the lock file pins, nothing newer (a second
# or so for the one package).
cd "$web"
npm ci --no-audit --no-fund --loglevel=error
echo "engine/web: $(node -e 'const l=require("./package-lock.json");console.log(Object.keys(l.packages).filter(k=>k).map(k=>k.replace("node_modules/","")+" "+l.packages[k].version).join(", "))') installed"
