// One recorded signal against run time on a 2-D canvas, with a cursor at the replay's time.
// The curve is drawn once into an offscreen canvas; each frame only copies it and draws the
// cursor, so a plot of a few thousand points costs nothing per frame. Clicking or dragging on
// the plot seeks the replay there.

const INK = '#2b2f36';
const GRID = '#d9dde3';
const LINE = '#1f77b4';
const CURSOR = '#d62728';

function niceRange(values) {
  let lo = Infinity;
  let hi = -Infinity;
  for (const v of values) {
    if (v === null || !Number.isFinite(v)) continue;
    lo = Math.min(lo, v);
    hi = Math.max(hi, v);
  }
  if (!Number.isFinite(lo)) return [0, 1];
  if (hi - lo < 1e-12) return [lo - 0.5, hi + 0.5];
  const pad = 0.05 * (hi - lo);
  return [lo - pad, hi + pad];
}

function label(v) {
  const a = Math.abs(v);
  if (a !== 0 && (a < 1e-3 || a >= 1e5)) return v.toExponential(2);
  return Number(v.toPrecision(4)).toString();
}

export class SignalPlot {
  // signal: {name, unit, t: [s], v: [values]}; onSeek(runTime) when the user clicks the plot.
  constructor(parent, signal, onSeek) {
    this.signal = signal;
    this.canvas = document.createElement('canvas');
    this.canvas.className = 'signal-plot';
    this.canvas.setAttribute('aria-label', `${signal.name} against time`);
    parent.appendChild(this.canvas);
    this.ctx = this.canvas.getContext('2d');
    this.range = niceRange(signal.v);
    this.cursor = signal.t.length ? signal.t[0] : 0;
    const seekAt = (e) => {
      const r = this.canvas.getBoundingClientRect();
      const x = (e.clientX - r.left) * (this.canvas.width / r.width);
      onSeek(this.timeAt(x));
    };
    let dragging = false;
    this.canvas.addEventListener('pointerdown', (e) => { dragging = true; seekAt(e); });
    this.canvas.addEventListener('pointermove', (e) => { if (dragging) seekAt(e); });
    window.addEventListener('pointerup', () => { dragging = false; });
    // Redrawn at the size the layout gives it (a grid cell shrinks as plots are added).
    new ResizeObserver(() => this.resize()).observe(this.canvas);
    this.resize();
  }

  get t0() { return this.signal.t[0] ?? 0; }
  get t1() { return this.signal.t[this.signal.t.length - 1] ?? 1; }

  timeAt(x) {
    const f = (x - this.left) / Math.max(1, this.width);
    return this.t0 + Math.min(1, Math.max(0, f)) * (this.t1 - this.t0);
  }

  resize() {
    const dpr = window.devicePixelRatio || 1;
    const w = Math.max(200, this.canvas.clientWidth || 400);
    const h = Math.max(120, this.canvas.clientHeight || 160);
    this.canvas.width = Math.round(w * dpr);
    this.canvas.height = Math.round(h * dpr);
    this.dpr = dpr;
    this.left = 64 * dpr;
    this.right = 12 * dpr;
    this.top = 22 * dpr;
    this.bottom = 26 * dpr;
    this.width = this.canvas.width - this.left - this.right;
    this.height = this.canvas.height - this.top - this.bottom;
    this.background = document.createElement('canvas');
    this.background.width = this.canvas.width;
    this.background.height = this.canvas.height;
    this.drawCurve(this.background.getContext('2d'));
    this.draw();
  }

  x(t) { return this.left + ((t - this.t0) / Math.max(1e-12, this.t1 - this.t0)) * this.width; }
  y(v) { return this.top + (1 - (v - this.range[0]) / (this.range[1] - this.range[0])) * this.height; }

  drawCurve(g) {
    const d = this.dpr;
    const s = this.signal;
    g.fillStyle = '#ffffff';
    g.fillRect(0, 0, this.background.width, this.background.height);
    g.font = `${12 * d}px system-ui, sans-serif`;
    g.fillStyle = INK;
    g.textBaseline = 'top';
    g.fillText(s.unit ? `${s.name} [${s.unit}]` : s.name, this.left, 4 * d);
    g.strokeStyle = GRID;
    g.lineWidth = d;
    g.strokeRect(this.left, this.top, this.width, this.height);
    g.textBaseline = 'middle';
    g.textAlign = 'right';
    for (const v of this.range) g.fillText(label(v), this.left - 6 * d, this.y(v));
    g.textAlign = 'center';
    g.textBaseline = 'top';
    g.fillText(`${label(this.t0)} s`, this.left, this.top + this.height + 6 * d);
    g.fillText(`${label(this.t1)} s`, this.left + this.width, this.top + this.height + 6 * d);
    g.strokeStyle = LINE;
    g.lineWidth = 1.5 * d;
    g.beginPath();
    let pen = false;
    for (let i = 0; i < s.t.length; ++i) {
      const v = s.v[i];
      if (v === null || !Number.isFinite(v)) { pen = false; continue; }
      const px = this.x(s.t[i]);
      const py = this.y(v);
      if (pen) g.lineTo(px, py); else g.moveTo(px, py);
      pen = true;
    }
    g.stroke();
  }

  valueAt(t) {
    const s = this.signal;
    let lo = 0;
    let hi = s.t.length - 1;
    if (hi < 0) return null;
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if (s.t[mid] <= t) lo = mid; else hi = mid;
    }
    return Math.abs(s.t[hi] - t) < Math.abs(s.t[lo] - t) ? s.v[hi] : s.v[lo];
  }

  setTime(runTime) {
    this.cursor = runTime;
    this.draw();
  }

  draw() {
    const g = this.ctx;
    const d = this.dpr;
    g.drawImage(this.background, 0, 0);
    const x = this.x(Math.min(this.t1, Math.max(this.t0, this.cursor)));
    g.strokeStyle = CURSOR;
    g.lineWidth = 1.5 * d;
    g.beginPath();
    g.moveTo(x, this.top);
    g.lineTo(x, this.top + this.height);
    g.stroke();
    const v = this.valueAt(this.cursor);
    if (v !== null && Number.isFinite(v)) {
      g.font = `${12 * d}px system-ui, sans-serif`;
      g.fillStyle = CURSOR;
      g.textAlign = 'right';
      g.textBaseline = 'top';
      g.fillText(label(v), this.left + this.width, 4 * d);
    }
  }
}
