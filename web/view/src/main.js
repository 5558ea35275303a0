// skyweave's view: MAVs on the local east/north plane (a grid in metres; no map tiles, nothing is fetched), their
// trails coloured by state, the radio links and packets between them, and one selected MAV's facts and log.
// Frames come over a WebSocket from the skyweave binary (live run or replay); PROTOCOL.md says what they hold.
// Everything is drawn on one canvas in batches per colour, so 1000 MAVs cost a few draw calls, not 1000 nodes.
import { Plane } from './plane.js';
import { Links } from './links.js';
import { decodeFrame } from './frame.js';

const STATE_COLOURS = ['#7d8a96', '#e0b050', '#4fc3f7', '#ba68c8', '#ef5350']; // ground armed flying landing failed
const $ = (id) => document.getElementById(id);

const view = {
  hello: null,
  frame: null,      // the newest frame
  log: [],          // every event known: [t, mav, kind, detail]
  trails: new Map(),  // MAV id -> flat [east, north, ...] of its recent positions, newest last
  trailStates: new Map(),
  selected: null,
  fps: 0,
  framesDrawn: 0,
  framesReceived: 0,
  statesSeen: new Set(),
  over: false,
};
window.__skyweave = view;  // for the end-to-end test (tests/web) and for curious people

const canvas = $('plane');
const plane = new Plane(canvas);
const links = new Links();
view.links = links;

function legend() {
  const ul = $('legend');
  ul.textContent = '';
  const counts = new Array(STATE_COLOURS.length).fill(0);
  if (view.frame) for (const s of view.frame.state) counts[s]++;
  (view.hello?.states ?? []).forEach((name, i) => {
    const li = document.createElement('li');
    li.innerHTML = `<i style="background:${STATE_COLOURS[i]}"></i>${name} <span class="small">${counts[i]}</span>`;
    ul.appendChild(li);
  });
}

function trailLimit() {
  const n = view.frame ? view.frame.ids.length : 0;
  return n > 500 ? 12 : n > 100 ? 40 : 300;
}

function addToTrails(f) {
  const limit = trailLimit() * 2;
  for (let i = 0; i < f.ids.length; i++) {
    const id = f.ids[i];
    let t = view.trails.get(id);
    if (!t) view.trails.set(id, (t = []));
    const n = t.length;
    if (n >= 2 && Math.abs(t[n - 2] - f.east[i]) < 0.3 && Math.abs(t[n - 1] - f.north[i]) < 0.3) continue;
    t.push(f.east[i], f.north[i]);
    if (t.length > limit) t.splice(0, t.length - limit);
  }
}

function onFrame(f) {
  const previous = view.frame;
  if (view.hello?.source === 'replay' && previous && (f.t < previous.t || f.t - previous.t > 5)) {
    view.trails.clear();  // a jump of the slider: old trails would draw lines across the plane
    links.clear();
  }
  view.frame = f;
  view.framesReceived++;
  view.dirty = true;
  for (const s of f.state) view.statesSeen.add(view.hello.states[s]);
  for (const e of f.events) view.log.push(e);
  if (view.log.length > 50000) view.log.splice(0, view.log.length - 50000);
  addToTrails(f);
  const idx = new Map();
  for (let i = 0; i < f.ids.length; i++) idx.set(f.ids[i], i);
  f.index = idx;
  if (view.hello.source === 'replay') links.replace(f.packets, f.t, view.hello.packet_window_s);
  else links.add(f.packets, f.t);
  plane.include(f.east, f.north);
  facts();
  if (view.hello.source === 'replay') replayFrameArrived(f);
}

function facts() {
  const f = view.frame;
  if (!f) return;
  $('simtime').textContent = `${f.t.toFixed(1)} s` + (view.hello.duration_s ? ` / ${view.hello.duration_s} s` : '');
  $('speed').textContent = view.hello.source === 'replay' ? `replay ×${$('rate').value}` :
    `${f.speed_x.toFixed(1)}× real time` + (f.paused ? ' (paused)' : '');
  $('airborne').textContent = `${f.airborne} / ${f.ids.length}`;
  if (view.framesReceived % 5 === 1) legend();
  mavPanel();
}

function mavPanel() {
  const f = view.frame;
  const i = view.selected == null || !f ? undefined : f.index.get(view.selected);
  if (i === undefined) return;
  $('mavid').textContent = String(view.selected);
  $('mavstate').textContent = view.hello.states[f.state[i]];
  $('mavmode').textContent = f.modes[f.mode[i]];
  $('mavarmed').textContent = f.armed[i] ? 'yes' : 'no';
  $('mavalt').textContent = `${f.alt[i].toFixed(1)} m`;
  $('mavspeed').textContent = `${f.speed[i].toFixed(1)} m/s`;
  $('mavbattery').textContent = f.battery[i] > 0 ? `${f.battery[i].toFixed(2)} V` : '–';
  const lines = view.log.filter((e) => e[1] === view.selected && e[0] <= f.t + 1e-6).slice(-60);
  const key = lines.length + ':' + (lines.length ? lines[lines.length - 1][0] : '');
  const ol = $('log');
  if (ol.dataset.key === key + view.selected) return;
  ol.dataset.key = key + view.selected;
  ol.textContent = '';
  for (const [t, , kind, detail] of lines) {
    const li = document.createElement('li');
    li.textContent = `${t.toFixed(2).padStart(8)} ${kind}${detail ? ' ' + detail : ''}`;
    ol.appendChild(li);
  }
  ol.scrollTop = ol.scrollHeight;
}

// ---- drawing ----
function draw(now) {
  plane.begin();
  plane.grid();
  const f = view.frame;
  if (f) {
    links.draw(plane, f, $('linkcolour').value);
    drawTrails(f);
    links.drawPackets(plane, f, now);
    drawMavs(f);
  }
  view.framesDrawn++;
}

function drawTrails(f) {
  const ctx = plane.ctx;
  ctx.lineWidth = 1;
  const byState = STATE_COLOURS.map(() => []);
  for (let i = 0; i < f.ids.length; i++) byState[f.state[i]].push(f.ids[i]);
  byState.forEach((ids, s) => {
    if (!ids.length) return;
    ctx.strokeStyle = STATE_COLOURS[s];
    ctx.globalAlpha = 0.45;
    ctx.beginPath();
    for (const id of ids) {
      const t = view.trails.get(id);
      if (!t || t.length < 4) continue;
      ctx.moveTo(plane.x(t[0]), plane.y(t[1]));
      for (let k = 2; k < t.length; k += 2) ctx.lineTo(plane.x(t[k]), plane.y(t[k + 1]));
    }
    ctx.stroke();
  });
  ctx.globalAlpha = 1;
}

function drawMavs(f) {
  const ctx = plane.ctx;
  const n = f.ids.length;
  const size = n > 300 ? 4 : 8;
  for (let s = 0; s < STATE_COLOURS.length; s++) {
    ctx.fillStyle = STATE_COLOURS[s];
    ctx.beginPath();
    for (let i = 0; i < n; i++) {
      if (f.state[i] !== s) continue;
      ctx.rect(plane.x(f.east[i]) - size / 2, plane.y(f.north[i]) - size / 2, size, size);
    }
    ctx.fill();
  }
  if (n <= 60) {
    ctx.fillStyle = '#d8dee6';
    ctx.font = '11px system-ui, sans-serif';
    for (let i = 0; i < n; i++)
      ctx.fillText(`#${f.ids[i]} ${f.alt[i].toFixed(0)} m`, plane.x(f.east[i]) + 7, plane.y(f.north[i]) - 5);
  }
  const i = view.selected == null ? undefined : f.index.get(view.selected);
  if (i !== undefined) {
    ctx.strokeStyle = '#ffffff';
    ctx.lineWidth = 2;
    ctx.beginPath();
    ctx.arc(plane.x(f.east[i]), plane.y(f.north[i]), size + 4, 0, 2 * Math.PI);
    ctx.stroke();
  }
}

// Draw only when the picture changes: a new frame (at most 15 a second from skyweave; packet dots move on with
// each), or the user zooming, panning, choosing. The browser then leaves the rest of the CPU to the simulation it
// watches (on a small machine they share the cores): a headless Chromium drawing 1000 MAVs costs about 20 ms of CPU
// a drawing, most of it rasterising and compositing.
const MIN_DRAW_MS = 1000 / 30 - 2;  // while the user drags or zooms
let fpsFrames = 0;
let fpsSince = performance.now();
let lastDraw = 0;
view.dirty = true;
function loop(now) {
  requestAnimationFrame(loop);
  if (now - fpsSince >= 1000) {
    view.fps = (fpsFrames * 1000) / (now - fpsSince);
    fpsFrames = 0;
    fpsSince = now;
    $('fps').textContent = `${view.fps.toFixed(0)} frames/s, ${view.frame ? view.frame.ids.length : 0} MAVs`;
  }
  if (now - lastDraw < MIN_DRAW_MS || !view.dirty) return;
  lastDraw = now;
  view.dirty = false;
  draw(now);
  fpsFrames++;
}
requestAnimationFrame(loop);
for (const ev of ['wheel', 'dblclick']) canvas.addEventListener(ev, () => { view.dirty = true; });
window.addEventListener('mousemove', (ev) => { if (ev.buttons) view.dirty = true; });  // a drag pans the plane
window.addEventListener('resize', () => { view.dirty = true; });
$('linkcolour').addEventListener('change', () => { view.dirty = true; });

canvas.addEventListener('click', (ev) => {
  const f = view.frame;
  if (!f || plane.dragged) return;
  const r = canvas.getBoundingClientRect();
  const px = ev.clientX - r.left, py = ev.clientY - r.top;
  let best = null, bestD = 144;  // within 12 px
  for (let i = 0; i < f.ids.length; i++) {
    const dx = plane.x(f.east[i]) - px, dy = plane.y(f.north[i]) - py;
    const d = dx * dx + dy * dy;
    if (d < bestD) { bestD = d; best = f.ids[i]; }
  }
  if (best != null) select(best);
});

function select(id) {
  view.selected = id;
  view.dirty = true;
  $('log').dataset.key = '';
  mavPanel();
}
view.select = select;

// ---- connection ----
let socket = null;
function connect() {
  socket = new WebSocket(`ws://${location.host}/ws`);
  socket.binaryType = 'arraybuffer';
  socket.onmessage = (ev) => {
    if (typeof ev.data !== 'string') {  // frames are binary (PROTOCOL.md); hello and end are JSON
      const f = decodeFrame(ev.data);
      if (f && view.hello) onFrame(f);
      return;
    }
    const m = JSON.parse(ev.data);
    if (m.type === 'hello') hello(m);
    else if (m.type === 'end') ended();
  };
  socket.onclose = () => {
    if (!view.over) $('status').textContent = view.hello ? 'disconnected: the run is over or skyweave stopped' : 'cannot reach skyweave';
  };
}

function hello(h) {
  view.hello = h;
  view.log = h.log ?? [];
  $('scenario').textContent = h.scenario;
  $('network').textContent = typeof h.network === 'string' ? h.network : (h.network?.model ?? '–');
  $('status').textContent = h.source === 'replay' ? 'replay of a finished run' : 'live';
  if (h.source === 'live' && h.paced) $('pause').hidden = false;
  if (h.source === 'replay') startReplay(h);
  if (view.selected == null && h.ids.length) select(h.ids[0]);
  legend();
}

function ended() {
  view.over = true;
  $('status').textContent = 'run over: `skyweave view RUN_DIR` replays it';
  $('pause').hidden = true;
}

$('pause').addEventListener('click', () => {
  const pausing = $('pause').textContent === 'Pause';
  socket.send(JSON.stringify({ cmd: pausing ? 'pause' : 'resume' }));
  $('pause').textContent = pausing ? 'Resume' : 'Pause';
});

// ---- replay: the page keeps the time, the server answers each seek with that time's frame ----
const replay = { t: 0, playing: false, waiting: false, last: 0 };
function startReplay(h) {
  $('replay').hidden = false;
  const s = $('slider');
  s.min = String(h.start_s);
  s.max = String(h.end_s);
  replay.t = h.start_s;
  s.value = String(replay.t);
  seek(replay.t);
  setInterval(tick, 66);
}
function seek(t) {
  replay.t = Math.min(Math.max(t, view.hello.start_s), view.hello.end_s);
  $('slider').value = String(replay.t);
  $('replaytime').textContent = `${replay.t.toFixed(1)} s`;
  if (replay.waiting) return;  // the answer to the previous seek is on its way; the next tick asks again
  replay.waiting = true;
  replay.asked = replay.t;
  socket.send(JSON.stringify({ cmd: 'seek', t: replay.t }));
}
function replayFrameArrived() {
  replay.waiting = false;
  if (replay.asked !== replay.t) seek(replay.t);
}
function tick() {
  const now = performance.now();
  const dt = (now - (replay.last || now)) / 1000;
  replay.last = now;
  if (!replay.playing) return;
  const t = replay.t + dt * Number($('rate').value);
  if (t >= view.hello.end_s) setPlaying(false);
  seek(t);
}
function setPlaying(on) {
  replay.playing = on;
  $('play').textContent = on ? 'Pause' : 'Play';
}
$('play').addEventListener('click', () => {
  if (!replay.playing && replay.t >= view.hello.end_s) seek(view.hello.start_s);
  setPlaying(!replay.playing);
});
$('slider').addEventListener('input', (ev) => seek(Number(ev.target.value)));
view.seek = seek;
view.play = setPlaying;

connect();
