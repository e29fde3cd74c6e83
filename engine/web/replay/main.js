// The script every report.html loads (bundled with three.js into blaberus-replay.js). A run's
// page embeds its data in <script type="application/json" id="blaberus-replay-data">: the run's
// animated glTF as base64 and the signals to plot. A study's page lists its variants' pages and
// shows their replays side by side, each in an iframe opened with #embed, all driven by one
// clock here through postMessage. window.blaberusReplay is the page's state for scripts and
// tests: ready, error, start/end (run time, s), seek(t), play(), pause().
import { RobotView, loadGlb } from './robot_view.js';
import { SignalPlot } from './signal_plot.js';

const SPEEDS = [0.1, 0.25, 0.5, 1, 2];

function element(tag, attrs = {}, text = '') {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (text) e.textContent = text;
  return e;
}

function pageData() {
  const node = document.getElementById('blaberus-replay-data');
  return node ? JSON.parse(node.textContent) : null;
}

// Play / pause, speed, a time slider and the time read-out; calls back with run times.
class Controls {
  constructor(parent, start, end, step, onSeek, onPlay) {
    this.bar = element('div', { class: 'replay-controls' });
    this.button = element('button', { type: 'button', 'aria-label': 'play' }, 'Play');
    this.speed = element('select', { 'aria-label': 'playback speed' });
    for (const s of SPEEDS) {
      const o = element('option', { value: String(s) }, `${s}x`);
      if (s === 1) o.selected = true;
      this.speed.appendChild(o);
    }
    this.slider = element('input', { type: 'range', min: String(start), max: String(end), step: String(step), value: String(start),
                                     'aria-label': 'run time' });
    this.readout = element('span', { class: 'replay-time' });
    this.bar.append(this.button, this.speed, this.slider, this.readout);
    parent.appendChild(this.bar);
    this.button.addEventListener('click', () => onPlay(this.button.textContent === 'Play'));
    this.slider.addEventListener('input', () => onSeek(Number(this.slider.value)));
    this.end = end;
  }

  get rate() { return Number(this.speed.value); }

  show(t, playing) {
    this.slider.value = String(t);
    this.readout.textContent = `${t.toFixed(2)} s / ${this.end.toFixed(2)} s`;
    this.button.textContent = playing ? 'Pause' : 'Play';
    this.button.setAttribute('aria-label', playing ? 'pause' : 'play');
  }
}

// A clock in run time that the animation frames advance while playing, looping at the end.
class Player {
  constructor(start, end, draw) {
    Object.assign(this, { start, end, draw, time: start, playing: false, speed: 1, last: null });
    this.tick = this.tick.bind(this);
  }

  seek(t) {
    this.time = Math.min(this.end, Math.max(this.start, t));
    this.draw(this.time, this.playing);
  }

  play(on) {
    this.playing = on;
    this.last = null;
    if (on) requestAnimationFrame(this.tick);
    this.draw(this.time, this.playing);
  }

  tick(now) {
    if (!this.playing) return;
    if (this.last !== null) {
      let t = this.time + ((now - this.last) / 1000) * this.speed;
      if (t > this.end) t = this.start;
      this.time = t;
    }
    this.last = now;
    this.draw(this.time, true);
    requestAnimationFrame(this.tick);
  }
}

function exposeState(state) {
  window.blaberusReplay = Object.assign(window.blaberusReplay || {}, state);
}

async function runPage(data, embedded) {
  const section = document.getElementById('replay');
  const viewport = section.querySelector('.replay-viewport');
  for (const note of data.notes || []) section.appendChild(element('p', { class: 'replay-missing' }, note));
  if (!data.glb) {
    viewport.replaceWith(element('p', { class: 'replay-missing' }, data.why || 'This run has no replay.'));
    if (embedded) window.parent.postMessage({ blaberus: 'ready', duration: 0 }, '*');
    exposeState({ ready: true, replay: false });
    return;
  }
  const gltf = await loadGlb(data.glb);
  const view = new RobotView(viewport, gltf);
  const start = data.start;
  const end = start + view.duration;
  const plots = [];
  let controls = null;
  const draw = (t, playing) => {
    view.setTime(t - start);
    for (const p of plots) p.setTime(t);
    if (controls) controls.show(t, playing);
  };
  const player = new Player(start, end, draw);
  let followBox = null;
  if (!embedded) {
    controls = new Controls(section, start, end, data.step || 0.01, (t) => player.seek(t), (on) => player.play(on));
    controls.speed.addEventListener('change', () => { player.speed = controls.rate; });
    const follow = element('label', { class: 'replay-follow' });
    const box = element('input', { type: 'checkbox' });
    box.checked = true;
    box.addEventListener('change', () => { view.follow = box.checked; });
    followBox = box;
    follow.append(box, document.createTextNode(' follow the body'));
    controls.bar.appendChild(follow);
    const plotArea = element('div', { class: 'replay-plots' });
    section.appendChild(plotArea);
    for (const s of data.signals || []) plots.push(new SignalPlot(plotArea, s, (t) => player.seek(t)));
    document.addEventListener('keydown', (e) => {
      if (e.key === ' ' && e.target === document.body) { e.preventDefault(); player.play(!player.playing); }
    });
  } else {
    // A study page's frame: the parent's clock drives this replay.
    window.addEventListener('message', (e) => {
      const m = e.data || {};
      if (m.blaberus === 'seek') player.seek(start + m.t);
      if (m.blaberus === 'follow') view.follow = Boolean(m.on);
    });
    window.parent.postMessage({ blaberus: 'ready', duration: view.duration }, '*');
  }
  player.seek(start);
  exposeState({
    ready: true, replay: true, start, end, time: () => player.time,
    seek: (t) => player.seek(t), play: () => player.play(true), pause: () => player.play(false),
    setFollow: (on) => { view.follow = on; if (followBox) followBox.checked = on; }, robotImage: (w, h) => view.robotImage(w, h), canvasImage: (w, h) => view.canvasImage(w, h),
  });
}

// The study's variants side by side: one frame per chosen variant, one clock for all.
function studyPage(data) {
  const section = document.getElementById('replay');
  const grid = section.querySelector('.replay-grid');
  const picker = element('div', { class: 'replay-picker' });
  section.insertBefore(picker, grid);
  const frames = new Map();
  let duration = 0;
  const durations = new Map();
  const player = new Player(0, 0, (t, playing) => {
    for (const [name, f] of frames) f.contentWindow.postMessage({ blaberus: 'seek', t: Math.min(t, durations.get(name) ?? 0) }, '*');
    controls.show(t, playing);
  });
  const controls = new Controls(section, 0, 0, 0.01, (t) => player.seek(t), (on) => player.play(on));
  section.insertBefore(controls.bar, grid);
  controls.speed.addEventListener('change', () => { player.speed = controls.rate; });
  const setEnd = () => {
    duration = Math.max(0, ...durations.values());
    player.end = duration;
    controls.end = duration;
    controls.slider.max = String(duration);
    player.seek(player.time);
  };
  window.addEventListener('message', (e) => {
    const m = e.data || {};
    if (m.blaberus !== 'ready') return;
    for (const [name, f] of frames) if (f.contentWindow === e.source) durations.set(name, m.duration);
    setEnd();
    if ([...frames.keys()].every((n) => durations.has(n))) exposeState({ ready: true, start: 0, end: duration });
  });
  const show = (v, on) => {
    if (on && !frames.has(v.name)) {
      const cell = element('figure', { class: 'replay-cell', 'data-variant': v.name });
      const frame = element('iframe', { src: `${v.href}#embed`, title: `replay of ${v.name}`, loading: 'eager' });
      cell.append(frame, element('figcaption', {}, v.label ? `${v.name}: ${v.label}` : v.name));
      grid.appendChild(cell);
      frames.set(v.name, frame);
    } else if (!on && frames.has(v.name)) {
      grid.querySelector(`[data-variant="${CSS.escape(v.name)}"]`).remove();
      frames.delete(v.name);
      durations.delete(v.name);
      setEnd();
    }
  };
  const replayable = data.variants.filter((v) => v.replay);
  if (!replayable.length) {
    grid.replaceWith(element('p', { class: 'replay-missing' }, 'No variant of this study has a replay.'));
    exposeState({ ready: true, replay: false });
    return;
  }
  replayable.forEach((v, i) => {
    const label = element('label');
    const box = element('input', { type: 'checkbox' });
    box.checked = i < (data.shown || 4);
    box.addEventListener('change', () => show(v, box.checked));
    label.append(box, document.createTextNode(` ${v.name}`));
    picker.appendChild(label);
    if (box.checked) show(v, true);
  });
  exposeState({ ready: false, replay: true, seek: (t) => player.seek(t), play: () => player.play(true), pause: () => player.play(false) });
}

async function main() {
  document.getElementById('replay-missing')?.remove();
  const embedded = window.location.hash === '#embed';
  if (embedded) document.documentElement.classList.add('embed');
  const data = pageData();
  if (!data) return;
  try {
    if (data.kind === 'study') studyPage(data);
    else await runPage(data, embedded);
  } catch (e) {
    exposeState({ ready: false, error: String(e && e.message ? e.message : e) });
    console.error('replay:', e);
  }
}

main();
