// The live explorer's page: a progressive view of the scene (a coarse frame first, then the
// full one), orbit/pan/zoom, the scene's YAML in an editor, and a probe of the clicked point
// with its eq.-7 trajectories drawn over the image. Plain browser JavaScript, no build step;
// the server's endpoints are listed in docs/serve.md.
'use strict';

// The view's size in pixels, the scene's image size fitted into 640×640 (set at start).
let W = 640, H = 480;
const COARSE = 4;                // the coarse frame is W/COARSE × H/COARSE at 1 sample
const $ = (id) => document.getElementById(id);
const canvas = $('frame'), context = canvas.getContext('2d');

const state = {
  camera: null,        // the view being shown: {eye, target, up, fov}
  sceneCamera: null,   // the scene's own (auto-framed) view
  version: -1,         // the scene version of the frame shown
  textVersion: -1,     // the editor text's version on the server
  generation: 0,       // bumped per view request: older answers are dropped
  pendingEdit: null,   // a debounce timer
  probe: null,         // the last probed pixel {x, y}
};
// What the page did, for the browser tests and for anyone curious (see docs/serve.md).
window.explorer = { frames: [], probes: [], problems: [] };

// --- small vector helpers -------------------------------------------------------------
const add = (a, b) => a.map((v, i) => v + b[i]);
const sub = (a, b) => a.map((v, i) => v - b[i]);
const scale = (a, s) => a.map((v) => v * s);
const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                         a[0] * b[1] - a[1] * b[0]];
const norm = (a) => Math.hypot(a[0], a[1], a[2]);
const unit = (a) => scale(a, 1 / norm(a));
// v rotated by angle (radians) about the unit axis k (Rodrigues).
function rotate(v, k, angle) {
  const c = Math.cos(angle), s = Math.sin(angle);
  return add(add(scale(v, c), scale(cross(k, v), s)), scale(k, dot(k, v) * (1 - c)));
}

// --- frames ---------------------------------------------------------------------------
function viewParams(extra) {
  const p = new URLSearchParams(extra);
  p.set('mapping', $('mapping').value);
  p.set('aov', $('aov').value);
  if (state.camera) {
    for (const key of ['eye', 'target', 'up']) p.set(key, state.camera[key].join(','));
    p.set('fov', state.camera.fov);
  }
  return p;
}

// size: {width, height} in pixels, or {shrink} (the scene's image size divided by it).
async function fetchFrame(size, spp) {
  const response = await fetch('/api/frame?' + viewParams({ ...size, spp }));
  if (response.status === 409) return null;  // overtaken by a newer frame
  if (!response.ok) throw new Error((await response.json()).error);
  const camera = JSON.parse(response.headers.get('X-Blobtex-Camera'));
  const stats = JSON.parse(response.headers.get('X-Blobtex-Stats'));
  const version = Number(response.headers.get('X-Blobtex-Version'));
  const image = await createImageBitmap(await response.blob());
  return { camera, stats, version, image, width: image.width, height: image.height, spp };
}

function draw(frame, kind, started) {
  context.imageSmoothingEnabled = kind === 'coarse';
  context.drawImage(frame.image, 0, 0, W, H);
  if (!state.camera) state.camera = frame.camera;
  if (!state.sceneCamera) state.sceneCamera = frame.camera;
  state.version = frame.version;
  const ms = performance.now() - started;
  window.explorer.frames.push({ kind, version: frame.version, at: performance.now(), ms,
                                width: frame.width, height: frame.height });
  showStats(frame, kind, ms);
}

// A coarse frame at once, then (unless the mouse is still moving) the full one. Each request
// supersedes the previous: the server drops or cancels the older render.
// `coarse`: a coarse frame already asked for (the first, sent before the page knew its size).
async function requestView({ coarseOnly = false, coarse: asked = null, started = performance.now() } = {}) {
  const generation = ++state.generation;
  try {
    const coarse = await (asked ?? fetchFrame({ width: W / COARSE, height: H / COARSE }, 1));
    if (generation !== state.generation) return;
    if (coarse) draw(coarse, 'coarse', started);
    if (coarseOnly) return;
    const spp = Math.max(1, Math.min(64, Number($('spp').value) || 1));
    const full = await fetchFrame({ width: W, height: H }, spp);
    if (generation !== state.generation || !full) return;
    draw(full, 'full', started);
    if (state.probe) probe(state.probe.x, state.probe.y);  // the paths follow the view
  } catch (error) {
    $('status').textContent = error.message;
  }
}

function showStats(frame, kind, ms) {
  const s = frame.stats;
  const rows = [
    ['frame', `${frame.width}×${frame.height}, ${frame.spp} spp (${kind})`],
    ['time', `${ms.toFixed(0)} ms (render ${(1000 * s.seconds_total).toFixed(0)} ms)`],
    ['rays/s', (s.rays / Math.max(s.seconds_total, 1e-9) / 1e6).toFixed(2) + ' M'],
    ['field evaluations/ray', s.field_evaluations_per_ray.toFixed(1)],
    ['trajectories', s.trajectories.toLocaleString()],
    ['trajectory steps', s.trajectory_steps.toLocaleString()],
    ['texturing share', (100 * s.seconds_texturing / Math.max(s.seconds_threads, 1e-9))
      .toFixed(1) + ' %'],
  ];
  $('stats').innerHTML = rows.map(([k, v]) => `<tr><td>${k}</td><td>${v}</td></tr>`).join('');
  $('status').textContent = `scene v${frame.version} · ${kind} frame in ${ms.toFixed(0)} ms`;
}

// --- the mouse ------------------------------------------------------------------------
function orbit(dx, dy) {
  const c = state.camera, up = unit(c.up);
  let offset = sub(c.eye, c.target);
  offset = rotate(offset, up, -dx * 0.01);
  const right = unit(cross(offset, up));
  const turned = rotate(offset, right, -dy * 0.01);
  // Not over the pole: the view would flip.
  if (Math.abs(dot(unit(turned), up)) < 0.995) offset = turned;
  c.eye = add(c.target, offset);
}

function pan(dx, dy) {
  const c = state.camera;
  const forward = sub(c.target, c.eye), distance = norm(forward);
  const right = unit(cross(forward, c.up)), up = unit(cross(right, forward));
  const perPixel = 2 * distance * Math.tan(c.fov * Math.PI / 360) / H;
  const move = add(scale(right, -dx * perPixel), scale(up, dy * perPixel));
  c.eye = add(c.eye, move);
  c.target = add(c.target, move);
}

function zoom(wheel) {
  const c = state.camera;
  const factor = Math.exp(Math.max(-1, Math.min(1, wheel * 0.001)));
  c.eye = add(c.target, scale(sub(c.eye, c.target), factor));
}

function pixelOf(event) {
  const r = canvas.getBoundingClientRect();
  return { x: (event.clientX - r.left) * W / r.width, y: (event.clientY - r.top) * H / r.height };
}

let drag = null;
$('view').addEventListener('contextmenu', (e) => e.preventDefault());
$('view').addEventListener('mousedown', (e) => {
  if (!state.camera) return;
  drag = { x: e.clientX, y: e.clientY, start: pixelOf(e), moved: false,
           panning: e.shiftKey || e.button === 2 };
  $('view').classList.add('dragging');
});
window.addEventListener('mousemove', (e) => {
  if (!drag) return;
  const dx = e.clientX - drag.x, dy = e.clientY - drag.y;
  if (!drag.moved && Math.hypot(e.clientX - drag.x, e.clientY - drag.y) < 3) return;
  drag.moved = true;
  drag.x = e.clientX;
  drag.y = e.clientY;
  if (drag.panning) pan(dx, dy); else orbit(dx, dy);
  clearOverlay();
  requestView({ coarseOnly: true });
});
window.addEventListener('mouseup', () => {
  if (!drag) return;
  const wasClick = !drag.moved, at = drag.start;
  drag = null;
  $('view').classList.remove('dragging');
  if (wasClick) probe(at.x, at.y); else requestView();
});
$('view').addEventListener('wheel', (e) => {
  if (!state.camera) return;
  e.preventDefault();
  zoom(e.deltaY);
  clearOverlay();
  clearTimeout(state.wheelTimer);
  requestView({ coarseOnly: true });
  state.wheelTimer = setTimeout(() => requestView(), 150);
}, { passive: false });
$('reset-view').addEventListener('click', () => {
  if (state.sceneCamera) state.camera = structuredClone(state.sceneCamera);
  clearOverlay();
  requestView();
});
for (const id of ['mapping', 'aov', 'spp']) $(id).addEventListener('change', () => requestView());

// --- the probe ------------------------------------------------------------------------
const PathColors = ['#e6194b', '#3cb44b', '#4363d8', '#f58231', '#911eb4', '#42d4f4',
                    '#f032e6', '#bfef45', '#469990', '#9a6324'];
const fmt = (v) => (typeof v === 'number' ? Number(v.toPrecision(6)).toString() : String(v));
const vec = (a) => '(' + a.map(fmt).join(', ') + ')';

function clearOverlay() { $('overlay').innerHTML = ''; }

async function probe(x, y) {
  state.probe = { x, y };
  const p = viewParams({ x, y, width: W, height: H });
  const response = await fetch('/api/probe?' + p);
  const answer = await response.json();
  if (!response.ok) { $('probe').textContent = answer.error; return; }
  window.explorer.probes.push({ x, y, answer });
  clearOverlay();
  if (!answer.hit) { $('probe').textContent = 'No surface under this pixel.'; return; }
  const r = answer.probe;
  let html = `<table>
    <tr><th>point</th><td colspan="4" id="probe-point">${vec(r.point)}</td></tr>
    <tr><th>field</th><td colspan="4" id="probe-field">${fmt(r.field)}</td></tr>
    <tr><th>gradient</th><td colspan="4" id="probe-gradient">${vec(r.gradient)}</td></tr>
    <tr><th>colour</th><td colspan="4">${r.color ? vec(r.color) : '—'}</td></tr>
    <tr><th>primitive</th><th>weight</th><th>uv</th><th>method</th><th>steps</th></tr>`;
  r.primitives.forEach((q, i) => {
    const colour = PathColors[i % PathColors.length];
    html += `<tr class="probe-primitive"><td><span class="swatch" style="background:${colour}">
      </span>${q.name}</td><td>${fmt(q.weight)}</td><td>${q.uv ? vec(q.uv) : '—'}</td>
      <td>${q.method ?? '—'}</td><td>${q.steps ?? '—'}</td></tr>`;
  });
  $('probe').innerHTML = html + '</table>';
  const svg = $('overlay');
  const ns = 'http://www.w3.org/2000/svg';
  answer.trajectories.forEach((t) => {
    const i = r.primitives.findIndex((q) => q.name === t.name);
    const line = document.createElementNS(ns, 'polyline');
    line.setAttribute('points', t.points.map(([px, py]) => `${px},${py}`).join(' '));
    line.setAttribute('stroke', PathColors[i % PathColors.length]);
    svg.appendChild(line);
  });
  const dot = document.createElementNS(ns, 'circle');
  dot.setAttribute('cx', x);
  dot.setAttribute('cy', y);
  dot.setAttribute('r', 3.5);
  svg.appendChild(dot);
}

// --- the editor -----------------------------------------------------------------------
const editor = $('editor'), gutter = $('gutter');

function showGutter(badLine) {
  const lines = editor.value.split('\n').length;
  let html = '';
  for (let i = 1; i <= lines; ++i) html += i === badLine ? `<span class="bad">${i}</span>` : i + '\n';
  gutter.innerHTML = html;
  gutter.scrollTop = editor.scrollTop;
}

function showState(s) {
  // Versions only grow: an answer older than one already shown (a poll sent before an edit,
  // answered after it) is stale.
  if (s.text_version < state.textVersion) return;
  state.textVersion = s.text_version;
  $('save').disabled = !s.unsaved || !!s.problem || !s.file_backed;
  $('file').textContent = s.file + (s.unsaved ? ' (unsaved)' : '');
  const box = $('problem');
  if (s.problem) {
    box.hidden = false;
    const where = s.problem.line ? `line ${s.problem.line}, column ${s.problem.column}: ` : '';
    box.textContent = where + s.problem.message;
    window.explorer.problems.push(s.problem);
  } else {
    box.hidden = true;
  }
  showGutter(s.problem ? s.problem.line : 0);
}

async function sendEdit() {
  state.pendingEdit = null;
  const response = await fetch('/api/scene', { method: 'PUT', body: editor.value });
  const s = await response.json();
  showState(s);
  if (s.version !== state.version && !s.problem) requestView();
}

editor.addEventListener('input', () => {
  clearTimeout(state.pendingEdit);
  state.pendingEdit = setTimeout(sendEdit, 15);
  showGutter(0);
});
editor.addEventListener('scroll', () => { gutter.scrollTop = editor.scrollTop; });
editor.addEventListener('keydown', (e) => {  // Tab inserts two spaces (YAML has no tabs)
  if (e.key !== 'Tab') return;
  e.preventDefault();
  editor.setRangeText('  ', editor.selectionStart, editor.selectionEnd, 'end');
  editor.dispatchEvent(new Event('input'));
});
$('save').addEventListener('click', async () => {
  const response = await fetch('/api/save', { method: 'POST' });
  const s = await response.json();
  if (!response.ok) { $('status').textContent = s.error; return; }
  showState(s);
  $('status').textContent = 'saved';
});

// The file may change on disk (another editor): the page follows it.
async function poll() {
  try {
    const s = await (await fetch('/api/state')).json();
    if (s.text_version > state.textVersion && !state.pendingEdit) {
      editor.value = await (await fetch('/api/scene')).text();
      showState(s);
    }
    if (s.version !== state.version && !s.problem && state.version >= 0) requestView();
  } finally {
    setTimeout(poll, 300);
  }
}

function fitView(image) {
  const fit = Math.min(640 / image.width, 640 / image.height);
  W = Math.round(image.width * fit);
  H = Math.round(image.height * fit);
  if (W % COARSE) W -= W % COARSE;
  if (H % COARSE) H -= H % COARSE;
  canvas.width = W;
  canvas.height = H;
  for (const e of [$('view'), canvas, $('overlay')]) {
    e.style.width = W + 'px';
    e.style.height = H + 'px';
  }
  $('overlay').setAttribute('viewBox', `0 0 ${W} ${H}`);
  $('spp').value = image.spp;
}

async function start() {
  // The first coarse frame is asked for with the state and the text, not after them, and
  // smaller than the later ones: it only holds the view until the full frame comes.
  const started = performance.now();
  const coarse = fetchFrame({ shrink: 2 * COARSE }, 1);
  const [s, text] = await Promise.all([fetch('/api/state').then((r) => r.json()),
                                       fetch('/api/scene').then((r) => r.text())]);
  if (s.image) fitView(s.image);
  editor.value = text;
  showState(s);
  await requestView({ coarse, started });
  setTimeout(poll, 300);
}
start();
