// Watches a live view in headless Chromium until the run ends, then prints the page's frame rate and how many frames
// it received: node watch_view.mjs NODE_MODULES URL (scripts/view-overhead runs it beside a benchmark run).
import { resolve } from 'node:path';

const [nodeModules, url] = process.argv.slice(2);
const { chromium } = await import(resolve(nodeModules, 'playwright-core/index.mjs'));
const browser = await chromium.launch({ executablePath: process.env.SKYWEAVE_CHROMIUM ?? '/usr/bin/chromium', args: ['--no-sandbox'] });
// the browser is closed however the watch ends (a run already over refuses the connection): a Chromium left
// running keeps the caller's output pipe open, and ctest waited for it until its timeout
try {
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  await page.goto(url, { timeout: 30e3 });
  const t0 = Date.now();
  let samples = [];
  for (;;) {
    await page.waitForTimeout(1000);
    const s = await page.evaluate(() => ({ fps: window.__skyweave.fps, over: window.__skyweave.over, received: window.__skyweave.framesReceived }))
      .catch(() => null);
    if (!s || s.over || Date.now() - t0 > 3600e3) break;
    if (s.received > 0) samples.push(s.fps);
    samples.last = s.received;
  }
  samples.sort((a, b) => a - b);
  const median = samples.length ? samples[Math.floor(samples.length / 2)] : 0;
  console.log(JSON.stringify({ median_fps: median, min_fps: samples[0] ?? 0, frames_received: samples.last ?? 0 }));
} finally {
  await browser.close();
}
