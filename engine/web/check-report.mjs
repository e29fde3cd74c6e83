// Opens a report.html in Debian's headless chromium (through puppeteer-core, which downloads no
// browser) from disk, with no flag that loosens file access, and checks what a reader would
// see: the page logs no error and loads every resource; its replay gets ready; at each of the
// given run times the robot is drawn (alone, it covers part of the view) and the visible canvas
// is not blank, and both differ between the first and the last time. Saves a screenshot per time.
//   node engine/web/check-report.mjs RUN/report.html --times 0.8,1.6 [--screenshots DIR] [--study]
// Prints one JSON line of what it measured; exit 0 when every check holds, 1 when one fails
// (naming it), 2 on bad arguments.
import fs from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';
import puppeteer from 'puppeteer-core';

function usage(message) {
  console.error(`error: ${message}\nusage: node check-report.mjs REPORT.html --times T1,T2[,...] [--screenshots DIR] [--study]`);
  process.exit(2);
}

const args = process.argv.slice(2);
let page = null;
let times = [];
let shots = null;
let study = false;
for (let i = 0; i < args.length; ++i) {
  if (args[i] === '--times') times = (args[++i] || '').split(',').map(Number);
  else if (args[i] === '--screenshots') shots = args[++i];
  else if (args[i] === '--study') study = true;
  else if (!page) page = args[i];
  else usage(`unexpected argument '${args[i]}'`);
}
if (!page || !fs.existsSync(page)) usage(`no report page '${page ?? ''}'`);
if (times.length < 2 || times.some((t) => !Number.isFinite(t))) usage('--times needs two or more run times in seconds');
if (shots) fs.mkdirSync(shots, { recursive: true });

const chromium = process.env.CHROMIUM || '/usr/bin/chromium';
// As root chromium needs --no-sandbox; WebGL then runs on SwiftShader, which newer chromium
// only uses when asked (--enable-unsafe-swiftshader: a GPU-security switch, not file access).
const browser = await puppeteer.launch({
  executablePath: chromium,
  headless: true,
  args: ['--no-sandbox', '--disable-gpu', '--enable-unsafe-swiftshader', '--disable-background-networking',
         '--disable-component-update', '--no-first-run', '--window-size=1280,1000'],
});
const failures = [];
const errors = [];
try {
  const tab = await browser.newPage();
  await tab.setViewport({ width: 1280, height: 1000 });
  tab.on('console', (m) => { if (m.type() === 'error') errors.push(`console: ${m.text()}`); });
  tab.on('pageerror', (e) => errors.push(`page error: ${e.message}`));
  tab.on('requestfailed', (r) => errors.push(`failed to load ${r.url()}: ${r.failure()?.errorText}`));
  await tab.goto(pathToFileURL(path.resolve(page)).href, { waitUntil: 'load' });
  await tab.waitForFunction('window.blaberusReplay && (window.blaberusReplay.ready || window.blaberusReplay.error)', { timeout: 60000 });
  const state = await tab.evaluate(() => ({ ready: window.blaberusReplay.ready, error: window.blaberusReplay.error || null,
                                            replay: window.blaberusReplay.replay, start: window.blaberusReplay.start,
                                            end: window.blaberusReplay.end }));
  if (state.error) failures.push(`the replay failed: ${state.error}`);
  if (!state.replay) failures.push('the page has no replay');
  const measured = [];
  if (!failures.length) {
    // A study page: the first variant's frame, driven by the page's clock through postMessage.
    const frame = study ? tab.frames().find((f) => f !== tab.mainFrame()) : tab.mainFrame();
    if (!frame) failures.push('the study page shows no variant frame');
    if (frame) await frame.evaluate(() => window.blaberusReplay.setFollow(false));
    for (const t of frame ? times : []) {
      await tab.evaluate((time) => window.blaberusReplay.seek(time), t);
      if (study)
        await frame.waitForFunction((time) => {
          const r = window.blaberusReplay;
          return Math.abs(r.time() - r.start - Math.min(time, r.end - r.start)) < 1e-6;
        }, { timeout: 10000 }, t);
      // Two animation frames: the seek's render, then the composited page for the screenshot.
      await tab.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
      const robot = frame && await frame.evaluate(() => window.blaberusReplay.robotImage(160, 120));
      const canvas = frame && await frame.evaluate(() => window.blaberusReplay.canvasImage(160, 120));
      if (shots) await tab.screenshot({ path: path.join(shots, `replay_${t}s.png`) });
      measured.push({ t, covered: robot ? robot.covered : 0, grey: robot ? robot.grey : [],
                      canvas: canvas ? canvas.covered : 0, canvasGrey: canvas ? canvas.grey : [] });
    }
  }
  // The robot alone must cover part of the view, and the visible canvas must not be blank.
  for (const m of measured) {
    if (!(m.covered > 0.01)) failures.push(`at ${m.t} s the robot covers ${(100 * m.covered).toFixed(2)} % of the view: not drawn`);
    if (!(m.canvas > 0.05)) failures.push(`at ${m.t} s only ${(100 * m.canvas).toFixed(2)} % of the replay's canvas is not background: blank`);
  }
  const differing = (a, b) => {
    let n = 0;
    for (let i = 0; i < a.length; ++i) if (Math.abs(a[i] - b[i]) > 24) n += 1;
    return n / Math.max(1, a.length);
  };
  let changed = 0;
  let canvasChanged = 0;
  if (measured.length >= 2) {
    const [first, last] = [measured[0], measured[measured.length - 1]];
    changed = differing(first.grey, last.grey);
    canvasChanged = differing(first.canvasGrey, last.canvasGrey);
    if (!(changed > 0.002)) failures.push(`the pose at ${first.t} s and ${last.t} s look the same (${(100 * changed).toFixed(3)} % of pixels differ)`);
    if (!(canvasChanged > 0.002)) failures.push(`the replay's canvas at ${first.t} s and ${last.t} s looks the same (${(100 * canvasChanged).toFixed(3)} % of pixels differ)`);
  }
  for (const e of errors) failures.push(e);
  console.log(JSON.stringify({ page, start: state.start, end: state.end, errors: errors.length,
                               covered: measured.map((m) => Number(m.covered.toFixed(4))), changed: Number(changed.toFixed(4)),
                               canvas: measured.map((m) => Number(m.canvas.toFixed(4))), canvas_changed: Number(canvasChanged.toFixed(4)) }));
} finally {
  await browser.close();
}
if (failures.length) {
  for (const f of failures) console.error(`check-report: ${f}`);
  process.exit(1);
}
