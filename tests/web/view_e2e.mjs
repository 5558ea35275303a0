// End-to-end test of the web view in headless Chromium (Debian's chromium, driven by playwright-core from the view's
// npm packages; no browser is downloaded). Three parts, each a real skyweave process:
//   1. three-mav live, paced at 4x: the three MAVs appear, their states change (ground -> flying -> ground),
//      pause/resume from the page stops and restarts simulated time, frame rate >= 10/s
//   2. the 1000-MAV benchmark swarm live at --speed max (a 20 s variant): 1000 MAVs drawn, states change, >= 10/s
//   3. `skyweave view` of the three-mav run: the slider's times give the frames of those times, play advances
// Screenshots (view-*.png) and the figures (view-e2e.json) go to the artefact folder.
// usage: node view_e2e.mjs SKYWEAVE SOURCE_DIR NODE_MODULES ARTEFACT_DIR
import { spawn } from 'node:child_process';
import { mkdirSync, rmSync, writeFileSync } from 'node:fs';
import { join, resolve } from 'node:path';

const [skyweave, source, nodeModules, artefacts] = process.argv.slice(2);
if (!artefacts) {
  console.error('usage: node view_e2e.mjs SKYWEAVE SOURCE_DIR NODE_MODULES ARTEFACT_DIR');
  process.exit(2);
}
const { chromium } = await import(resolve(nodeModules, 'playwright-core/index.mjs'));
const CHROMIUM = process.env.SKYWEAVE_CHROMIUM ?? '/usr/bin/chromium';
// the frame rate a page must reach; a sanitizer build sets a lower floor (tests/web/CMakeLists.txt: its view thread
// costs several times more, and the view's 5 %-of-a-core budget then takes fewer frames, by design)
const MIN_FPS = Number(process.env.SKYWEAVE_VIEW_MIN_FPS ?? 10);
if (!(MIN_FPS > 0)) {
  console.error(`SKYWEAVE_VIEW_MIN_FPS must be a positive number, not "${process.env.SKYWEAVE_VIEW_MIN_FPS}"`);
  process.exit(2);
}
mkdirSync(artefacts, { recursive: true });
const figures = {};
const children = new Set();

function fail(message) {
  console.error(`FAIL: ${message}`);
  for (const c of children) c.kill('SIGKILL');
  process.exit(1);
}
function check(cond, message) {
  if (!cond) fail(message);
  console.log(`ok: ${message}`);
}
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

// starts skyweave and resolves with the view's URL once it prints it (stderr: "skyweave: view: http://...")
function start(args, label) {
  const child = spawn(skyweave, args, { cwd: source, stdio: ['ignore', 'pipe', 'pipe'] });
  children.add(child);
  child.exited = new Promise((resolve) => child.on('exit', (code, signal) => { children.delete(child); resolve({ code, signal }); }));
  let err = '';
  const url = new Promise((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error(`${label}: no view address within 60 s; stderr: ${err}`)), 60000);
    child.stderr.on('data', (d) => {
      err += d;
      const m = /view: (http:\/\/127\.0\.0\.1:\d+\/)/.exec(err);
      if (m) { clearTimeout(timer); resolve(m[1]); }
    });
    child.on('exit', (code) => reject(new Error(`${label}: exited ${code} before serving the view; stderr: ${err}`)));
  });
  child.stdout.resume();
  return { child, url, stderr: () => err };
}

async function waitFor(page, predicate, arg, timeoutMs, what) {
  try {
    await page.waitForFunction(predicate, arg, { timeout: timeoutMs, polling: 100 });
  } catch {
    fail(`timed out after ${timeoutMs / 1000} s waiting for ${what}`);
  }
}

// frames drawn per second over `ms`, counted in the page (requestAnimationFrame callbacks that drew everything)
async function measureFps(page, ms) {
  const a = await page.evaluate(() => ({ n: window.__skyweave.framesDrawn, t: performance.now() }));
  await sleep(ms);
  const b = await page.evaluate(() => ({ n: window.__skyweave.framesDrawn, t: performance.now() }));
  return ((b.n - a.n) * 1000) / (b.t - a.t);
}

const state = (page) => page.evaluate(() => {
  const v = window.__skyweave;
  const f = v.frame;
  return f && { t: f.t, n: f.ids.length, states: Array.from(f.state, (s) => v.hello.states[s]), seen: [...v.statesSeen],
                received: v.framesReceived, over: v.over, log: v.log.length };
});

const browser = await chromium.launch({ executablePath: CHROMIUM, headless: true, args: ['--no-sandbox'] });
try {
  // ---- 1. three MAVs, live, paced ----
  {
    const out = join(artefacts, 'three-mav');
    rmSync(out, { recursive: true, force: true });
    const run = start(['run', 'scenarios/three-mav.yaml', '--out', out, '--speed', '4', '--no-gcs', '--quiet', '--view'], 'three-mav');
    const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
    await page.goto(await run.url);
    await waitFor(page, () => window.__skyweave.frame && window.__skyweave.frame.ids.length === 3, null, 20000, 'three MAVs');
    const first = await state(page);
    check(first.n === 3, 'three-mav: the page shows 3 MAVs');
    await waitFor(page, () => window.__skyweave.statesSeen.has('flying'), null, 60000, 'a MAV flying');
    // pause from the page: simulated time stands still, then goes on
    await page.click('#pause');
    await sleep(700);
    const paused = await state(page);
    await sleep(1500);
    const still = await state(page);
    check(still.t === paused.t, `three-mav: paused from the page, simulated time stays at ${paused.t} s`);
    await page.click('#pause');
    await waitFor(page, (t) => window.__skyweave.frame.t > t + 1, still.t, 10000, 'time to go on after resume');
    check(true, 'three-mav: resumed from the page, simulated time goes on');
    await page.click('#plane', { position: { x: 5, y: 5 } });  // a click off every MAV keeps the selection
    check(await page.evaluate(() => window.__skyweave.selected) === 1, 'three-mav: MAV 1 is selected at start');
    const panel = await page.evaluate(() => ['mavmode', 'mavarmed', 'mavalt', 'mavspeed', 'mavbattery'].map((id) => document.getElementById(id).textContent));
    check(panel.every((t) => t && t !== '–'), `three-mav: the selected MAV's mode, armed, altitude, speed and battery show (${panel.join(', ')})`);
    check(await page.locator('#log li').count() > 0, 'three-mav: the selected MAV has mission log lines');
    const fps = await measureFps(page, 3000);
    figures.three_mav_fps = fps;
    check(fps >= MIN_FPS, `three-mav: ${fps.toFixed(1)} frames/s >= ${MIN_FPS}`);
    await page.screenshot({ path: join(artefacts, 'view-three-mav-live.png') });
    await waitFor(page, () => window.__skyweave.over, null, 120000, 'the run to end');
    const last = await state(page);
    check(last.seen.includes('ground') && last.seen.includes('flying') && last.seen.includes('landing'),
          `three-mav: states seen ${last.seen.join(', ')} (ground, flying and landing among them)`);
    check(last.states.every((s) => s === 'ground'), 'three-mav: every MAV is back on the ground at the end');
    const exit = await run.child.exited;
    check(exit.code === 0, `three-mav: skyweave run exited ${exit.code}`);
    await page.close();
  }

  // ---- 2. 1000 MAVs, live, paced at 4x real time ----
  // paced (no ground-station ports) for 60 s simulated: unpaced, the swarm now flies its 20 s in a few wall seconds
  // and the run ended while the flying frame rate was being measured (3.7 frames/s of a run that had stopped)
  {
    const out = join(artefacts, 'swarm-1000');
    rmSync(out, { recursive: true, force: true });
    const run = start(['run', 'scenarios/bench-swarm.yaml', '--out', out, '--set', 'vehicles.0.count=1000',
                       '--set', 'vehicles.0.columns=32', '--set', 'duration_s=60', '--speed', '4', '--no-gcs', '--no-tlog',
                       '--quiet', '--view'], 'swarm-1000');
    const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
    await page.goto(await run.url);
    await waitFor(page, () => window.__skyweave.frame && window.__skyweave.frame.ids.length === 1000, null, 60000, '1000 MAVs');
    const early = await state(page);
    const fps = await measureFps(page, 5000);
    figures.swarm_1000_fps = fps;
    await page.screenshot({ path: join(artefacts, 'view-1000-live.png') });
    check(fps >= MIN_FPS, `1000 MAVs: ${fps.toFixed(1)} frames/s >= ${MIN_FPS}`);
    await waitFor(page, () => window.__skyweave.statesSeen.has('flying'), null, 120000, 'the swarm flying');
    const s = await state(page);
    const flying = (x) => x.states.filter((v) => v === 'flying').length;
    check(s.seen.length >= 2 && flying(s) > flying(early),
          `1000 MAVs: states change (seen ${s.seen.join(', ')}; flying ${flying(early)} at ${early.t} s, ${flying(s)} at ${s.t} s)`);
    // the swarm's messages (each MAV to the next, once a second while loitering) draw links and moving packets
    await waitFor(page, () => window.__skyweave.links.stats.size >= 500, null, 120000, 'links between 500 pairs');
    figures.swarm_1000_links = await page.evaluate(() => window.__skyweave.links.stats.size);
    figures.swarm_1000_fps_flying = await measureFps(page, 3000);
    check(figures.swarm_1000_fps_flying >= MIN_FPS, `1000 MAVs flying, with links and packets: ${figures.swarm_1000_fps_flying.toFixed(1)} frames/s >= ${MIN_FPS}`);
    await page.screenshot({ path: join(artefacts, 'view-1000-flying.png') });
    const exit = await run.child.exited;
    check(exit.code === 0, `1000 MAVs: skyweave run exited ${exit.code}`);
    await page.close();
  }

  // ---- 3. replay of the three-mav run ----
  {
    const view = start(['view', join(artefacts, 'three-mav')], 'view');
    const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
    await page.goto(await view.url);
    await waitFor(page, () => window.__skyweave.frame && window.__skyweave.hello.source === 'replay', null, 20000, 'the replay');
    const start0 = await state(page);
    check(start0.n === 3 && start0.states.every((x) => x === 'ground' || x === 'armed'),
          `replay: 3 MAVs on the ground at the start (${start0.states.join(', ')})`);
    const end = await page.evaluate(() => window.__skyweave.hello.end_s);
    await page.evaluate((t) => window.__skyweave.seek(t), end / 3);
    await waitFor(page, (t) => Math.abs(window.__skyweave.frame.t - t) < 0.01, end / 3, 10000, 'the frame at a third of the run');
    const mid = await state(page);
    check(mid.states.includes('flying'), `replay: at ${mid.t.toFixed(1)} s MAVs fly (${mid.states.join(', ')})`);
    await page.screenshot({ path: join(artefacts, 'view-replay.png') });
    await page.evaluate(() => window.__skyweave.play(true));
    await sleep(1500);
    const played = await state(page);
    check(played.t > mid.t + 2, `replay: playing moves time on (${mid.t.toFixed(1)} -> ${played.t.toFixed(1)} s)`);
    const fps = await measureFps(page, 2000);
    figures.replay_fps = fps;
    check(fps >= MIN_FPS, `replay: ${fps.toFixed(1)} frames/s >= ${MIN_FPS}`);
    view.child.kill('SIGINT');
    const exit = await view.child.exited;
    check(exit.code === 0, `replay: skyweave view ended by Ctrl-C exits ${exit.code}`);
    await page.close();
  }
} finally {
  await browser.close();
  for (const c of children) c.kill('SIGKILL');
}
writeFileSync(join(artefacts, 'view-e2e.json'), JSON.stringify(figures, null, 2) + '\n');
console.log(`figures: ${JSON.stringify(figures)}`);
