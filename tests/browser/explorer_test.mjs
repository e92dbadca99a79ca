// Browser test of `blobtex serve`: Debian's Chromium, headless, driven by playwright-core (from
// npm into .tools/). It starts the server on a copy of the default scene and checks, as a user
// would see it: the image appears; an edit re-renders; a click shows the probe of the point,
// equal to `blobtex probe` at that point, with its trajectories drawn; a parse error shows its
// line and keeps the last image; save writes the file. It prints the page's timings (first
// coarse frame after load, full frame, edit to new coarse frame) as JSON and leaves a
// screenshot in build/browser/. Timings are reported, not asserted: machines differ.
//
//   node tests/browser/explorer_test.mjs BLOBTEX_BINARY
import { spawn, execFileSync } from 'node:child_process';
import { mkdtempSync, writeFileSync, readFileSync, mkdirSync } from 'node:fs';
import { createRequire } from 'node:module';
import { tmpdir } from 'node:os';
import path from 'node:path';
import assert from 'node:assert/strict';

const root = path.resolve(path.dirname(new URL(import.meta.url).pathname), '../..');
const require = createRequire(path.join(root, '.tools/'));
const { chromium } = require('playwright-core');
const blobtex = path.resolve(process.argv[2] ?? path.join(root, 'build/release/blobtex'));

const dir = mkdtempSync(path.join(tmpdir(), 'blobtex-explorer-'));
const scenePath = path.join(dir, 'scene.yaml');
const original = execFileSync(blobtex, ['examples', 'fig7c'], { encoding: 'utf8' });
writeFileSync(scenePath, original);

const server = spawn(blobtex, ['serve', scenePath, '--port', '0'], { stdio: ['ignore', 'pipe', 'inherit'] });
const url = await new Promise((resolve, reject) => {
  let out = '';
  server.stdout.on('data', (d) => {
    out += d;
    const m = out.match(/http:\/\/127\.0\.0\.1:\d+\//);
    if (m) resolve(m[0]);
  });
  server.on('exit', (code) => reject(new Error(`blobtex serve exited with ${code}`)));
});

const browser = await chromium.launch({ executablePath: '/usr/bin/chromium',
                                        args: ['--no-sandbox', '--disable-gpu', '--disable-dev-shm-usage'] });
const timings = {};
try {
  const page = await browser.newPage({ viewport: { width: 1500, height: 900 } });
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto(url);
  const framesOf = (kind) => page.evaluate((k) => window.explorer.frames.filter((f) => f.kind === k), kind);
  const waitFrames = (kind, count) => page.waitForFunction(
    ([k, n]) => window.explorer.frames.filter((f) => f.kind === k).length >= n, [kind, count],
    { timeout: 60000 });

  // The image appears: coarse first, then full.
  await waitFrames('coarse', 1);
  await waitFrames('full', 1);
  const [coarse] = await framesOf('coarse');
  const [full] = await framesOf('full');
  timings.first_coarse_frame_ms = coarse.at;   // since navigation start
  timings.full_frame_ms = full.at;
  timings.full_frame_request_ms = full.ms;
  const lit = await page.evaluate(() => {
    const c = document.getElementById('frame');
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    let n = 0;
    for (let i = 0; i < d.length; i += 4) if (Math.abs(d[i] - d[i + 1]) + Math.abs(d[i + 1] - d[i + 2]) > 30) ++n;
    return n;
  });
  assert.ok(lit > 1000, `the full frame shows the textured model (coloured pixels: ${lit})`);

  // An edit to a radius re-renders: a new coarse frame of a newer scene version.
  const editor = page.locator('#editor');
  const text = await editor.inputValue();
  assert.equal(text, original);
  const edited = text.replace(/radius: ([0-9.]+)/, (m, r) => `radius: ${(Number(r) * 1.1).toFixed(3)}`);
  assert.notEqual(edited, text);
  const before = await page.evaluate(() => window.explorer.frames.length);
  const version = full.version;
  const typedAt = await page.evaluate((t) => {
    const e = document.getElementById('editor');
    e.value = t;
    const at = performance.now();
    e.dispatchEvent(new Event('input'));
    return at;
  }, edited);
  await page.waitForFunction(([n, v]) => window.explorer.frames.slice(n).some((f) => f.kind === 'coarse' && f.version > v),
                             [before, version], { timeout: 60000 });
  const editFrame = await page.evaluate(([n, v]) => window.explorer.frames.slice(n).find((f) => f.kind === 'coarse' && f.version > v),
                                        [before, version]);
  timings.edit_to_coarse_frame_ms = editFrame.at - typedAt;
  await page.waitForFunction(([n]) => window.explorer.frames.slice(n).some((f) => f.kind === 'full'), [before],
                             { timeout: 60000 });
  assert.equal(readFileSync(scenePath, 'utf8'), original, 'an edit alone does not write the file');

  // A click on the surface shows the probe of that point, equal to `blobtex probe` there.
  const box = await page.locator('#frame').boundingBox();
  await page.mouse.click(box.x + box.width / 2, box.y + box.height * 0.52);
  await page.waitForFunction(() => window.explorer.probes.length >= 1, null, { timeout: 60000 });
  const answer = await page.evaluate(() => window.explorer.probes.at(-1).answer);
  assert.ok(answer.hit, 'the middle of the view is on the surface');
  const point = answer.probe.point;
  // `blobtex probe` on the edited text (the page's, not yet saved) at the same point.
  writeFileSync(path.join(dir, 'edited.yaml'), edited);
  const reference = JSON.parse(execFileSync(blobtex, ['probe', path.join(dir, 'edited.yaml'), '--mapping', 'field'], {
    input: `${point.map((v) => v.toPrecision(17)).join(' ')}\n`, encoding: 'utf8' }));
  assert.deepEqual(answer.probe, reference, 'the page shows what blobtex probe prints');
  const shownField = await page.locator('#probe-field').textContent();
  assert.equal(Number(shownField), Number(reference.field.toPrecision(6)));
  const rows = await page.locator('.probe-primitive').count();
  assert.equal(rows, reference.primitives.length);
  const paths = await page.locator('#overlay polyline').count();
  assert.equal(paths, reference.primitives.length, 'one trajectory per primitive with weight');

  // A parse error shows its line; the last image stays.
  const framesBefore = await page.evaluate(() => window.explorer.frames.length);
  const broken = edited.replace(/\nmodel:/, '\nmodel: [\n');
  await editor.fill(broken);
  await page.waitForSelector('#problem:not([hidden])', { timeout: 10000 });
  const problem = await page.locator('#problem').textContent();
  const badLine = broken.split('\n').findIndex((l) => l.startsWith('model: [')) + 1;
  assert.match(problem, /^line \d+, column \d+: /);
  const line = Number(problem.match(/^line (\d+)/)[1]);
  assert.ok(line >= badLine, `the error is at or after the bad line (${line} vs ${badLine})`);
  assert.equal(await page.locator('#gutter .bad').textContent(), String(line));
  assert.equal(await page.evaluate(() => window.explorer.frames.length), framesBefore);

  // Back to the edited text; save writes it.
  await editor.fill(edited);
  await page.waitForSelector('#problem', { state: 'hidden', timeout: 10000 });
  await page.waitForFunction(() => !document.getElementById('save').disabled, null, { timeout: 10000 });
  assert.match(await page.locator('#file').textContent(), /\(unsaved\)$/);
  await page.locator('#save').click();
  // The file name loses its "(unsaved)" once the server has written the file. (The status bar
  // is no witness: the frames of the edit overwrite it.)
  await page.waitForFunction(() => !document.getElementById('file').textContent.endsWith('(unsaved)'),
                             null, { timeout: 10000 });
  assert.equal(readFileSync(scenePath, 'utf8'), edited);

  // Orbit: a drag sends coarse frames, the release a full one.
  const n = await page.evaluate(() => window.explorer.frames.length);
  await page.mouse.move(box.x + 100, box.y + 100);
  await page.mouse.down();
  for (let i = 1; i <= 5; ++i) await page.mouse.move(box.x + 100 + 12 * i, box.y + 100 + 3 * i);
  await page.mouse.up();
  await page.waitForFunction((k) => window.explorer.frames.slice(k).some((f) => f.kind === 'full'), n,
                             { timeout: 60000 });
  // The probe again after the view moved, to leave a screenshot with paths on it.
  await page.mouse.click(box.x + box.width / 2, box.y + box.height * 0.52);
  await page.waitForFunction(() => window.explorer.probes.length >= 2, null, { timeout: 60000 });
  mkdirSync(path.join(root, 'build/browser'), { recursive: true });
  await page.screenshot({ path: path.join(root, 'build/browser/explorer.png') });
  // Again in the warm browser (as a user's is): a reload, timed from its navigation start and
  // from its load event.
  await page.reload();
  await page.waitForFunction(() => window.explorer.frames.some((f) => f.kind === 'full'), null,
                             { timeout: 60000 });
  Object.assign(timings, await page.evaluate(() => {
    const load = performance.getEntriesByType('navigation')[0].loadEventEnd;
    const coarse = window.explorer.frames.find((f) => f.kind === 'coarse');
    const full = window.explorer.frames.find((f) => f.kind === 'full');
    return { warm_load_event_ms: load, warm_first_coarse_frame_ms: coarse.at,
             warm_full_frame_ms: full.at, warm_full_after_coarse_ms: full.at - coarse.at };
  }));
  assert.deepEqual(errors, [], 'no script errors on the page');
  console.log(JSON.stringify({ ok: true, timings }));
} finally {
  await browser.close();
  server.kill('SIGTERM');
}
