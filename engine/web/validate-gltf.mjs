#!/usr/bin/env node
// Validates a glTF 2.0 file (.glb or .gltf) with the Khronos glTF validator (npm package
// gltf-validator, pinned by package-lock.json here) and prints its report: one line per issue
// and a summary. Exit 0 when the file has no error, 1 when it has one, 2 for bad usage or an
// unreadable file, 3 when the validator is not installed (run engine/tools/install-web.sh).
//
//   node engine/web/validate-gltf.mjs FILE [--json] [--max-warnings N]
import { readFile } from "node:fs/promises";
import path from "node:path";
import { createRequire } from "node:module";
import { fileURLToPath } from "node:url";

const here = path.dirname(fileURLToPath(import.meta.url));
const args = process.argv.slice(2);
const json = args.includes("--json");
const mw = args.indexOf("--max-warnings");
const maxWarnings = mw >= 0 ? Number(args[mw + 1]) : Infinity;
const files = args.filter((a, i) => !a.startsWith("--") && (mw < 0 || i !== mw + 1));
if (files.length !== 1 || Number.isNaN(maxWarnings)) {
  console.error("usage: node validate-gltf.mjs FILE [--json] [--max-warnings N]");
  process.exit(2);
}

let validator;
try {
  // Required at run time, so that a missing install is one clear line, not a module stack trace.
  validator = createRequire(path.join(here, "package.json"))("gltf-validator");
} catch (e) {
  console.error(`error: the glTF validator is not installed in ${path.join(here, "node_modules")}: ` +
                "run bash engine/tools/install-web.sh (npm ci of engine/web/package-lock.json)");
  process.exit(3);
}
const v = validator;

const file = files[0];
let bytes;
try {
  bytes = new Uint8Array(await readFile(file));
} catch (e) {
  console.error(`error: ${file}: ${e.message}`);
  process.exit(2);
}

// No external resources: a .glb from `blaberus export gltf` is self-contained, so any URI it
// names is a problem worth seeing, not something to fetch.
const report = await v.validateBytes(bytes, {
  uri: path.basename(file),
  maxIssues: 1000,
  writeTimestamp: false,
  externalResourceFunction: (uri) => Promise.reject(new Error(`external resource ${uri} not allowed`)),
});

const is = report.issues;
if (json) {
  console.log(JSON.stringify(report, null, 2));
} else {
  const sev = ["error", "warning", "info", "hint"];
  for (const m of is.messages) console.log(`${file}: ${sev[m.severity] ?? m.severity}: ${m.code}: ${m.message}${m.pointer ? ` (${m.pointer})` : ""}`);
  const info = report.info ?? {};
  console.log(`${file}: ${is.numErrors} errors, ${is.numWarnings} warnings, ${is.numInfos} infos, ${is.numHints} hints` +
              ` (glTF ${info.version ?? "?"}, ${info.animationCount ?? 0} animations, ${info.totalVertexCount ?? 0} vertices,` +
              ` validator ${report.validatorVersion})`);
}
process.exit(is.numErrors > 0 || is.numWarnings > maxWarnings ? 1 : 0);
