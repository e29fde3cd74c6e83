#!/usr/bin/env bash
# Installs the JavaScript of engine/web exactly as engine/web/package-lock.json pins it (`npm ci`
# into engine/web/node_modules, git-ignored), then bundles three.js and the replay page's code
# (engine/web/replay/) with esbuild into engine/web/dist/blaberus-replay.js, the one classic
# script every report.html loads (a page opened from disk cannot import ES modules). Also
# installed: the Khronos glTF validator and puppeteer-core, which the tests use (puppeteer-core
# drives Debian's chromium; it downloads no browser). Needs node and npm
# (engine/tools/debian-packages.txt); run by install-packages.sh.
set -euo pipefail
web="$(cd "$(dirname "${BASH_SOURCE[0]}")/../web" && pwd)"
command -v npm >/dev/null || { echo "error: npm is not installed (apt-get install nodejs npm)" >&2; exit 1; }
cd "$web"
# npm ci removes node_modules and installs what the lock file pins, nothing newer.
npm ci --no-audit --no-fund --loglevel=error
mkdir -p dist
node_modules/.bin/esbuild replay/main.js --bundle --minify --format=iife --target=es2020 --legal-comments=eof \
  --log-level=warning --outfile=dist/blaberus-replay.js.partial
mv dist/blaberus-replay.js.partial dist/blaberus-replay.js
echo "engine/web: $(node -e 'const p=require("./package.json"),l=require("./package-lock.json");console.log(Object.keys(p.dependencies).map(k=>k+" "+l.packages["node_modules/"+k].version).join(", "))') installed; dist/blaberus-replay.js built"
