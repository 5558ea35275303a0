#!/usr/bin/env node
// Opens run reports (skyweave report) from disk in Debian's headless Chromium and checks that the page loads
// without errors, that every plot it drew has data (points > 0 and marks in its SVG), that the plots a run must
// have are there, and how long and how large it is; saves a full-page screenshot of each as a test artefact.
// Usage: report_test.js --artifacts DIR [--max-load-ms N] [--max-bytes N] [--expect id,id,...] REPORT.html...
// Exit 0 when every check on every report passed, 1 otherwise.
"use strict";
const { chromium } = require("playwright-core");
const fs = require("node:fs");
const path = require("node:path");
const { pathToFileURL } = require("node:url");

function parseArgs(argv) {
  const a = { artifacts: ".", maxLoadMs: Infinity, maxBytes: Infinity, expect: [], reports: [] };
  for (let i = 0; i < argv.length; ++i) {
    const k = argv[i];
    if (k === "--artifacts") a.artifacts = argv[++i];
    else if (k === "--max-load-ms") a.maxLoadMs = Number(argv[++i]);
    else if (k === "--max-bytes") a.maxBytes = Number(argv[++i]);
    else if (k === "--expect") a.expect = argv[++i].split(",").filter(Boolean);
    else a.reports.push(k);
  }
  if (!a.reports.length) throw new Error("usage: report_test.js --artifacts DIR [--max-load-ms N] [--max-bytes N] [--expect ids] REPORT.html...");
  return a;
}

async function checkReport(browser, file, args, fail) {
  const name = path.basename(path.dirname(path.resolve(file))) + "-" + path.basename(file, ".html");
  const bytes = fs.statSync(file).size;
  if (bytes > args.maxBytes) fail(`${file}: ${bytes} bytes, more than ${args.maxBytes}`);
  const page = await browser.newPage({ viewport: { width: 1000, height: 900 } });
  const errors = [];
  page.on("pageerror", (e) => errors.push(String(e)));
  page.on("console", (m) => m.type() === "error" && errors.push(m.text()));
  const requests = [];
  page.on("request", (r) => r.url().startsWith("file://") || requests.push(r.url()));
  const t0 = Date.now();
  await page.goto(pathToFileURL(path.resolve(file)).href);
  await page.waitForFunction(() => window.skyweaveReport && window.skyweaveReport.ready, null, { timeout: 60000 });
  const wallMs = Date.now() - t0;
  const state = await page.evaluate(() => {
    const r = window.skyweaveReport;
    return {
      readyMs: r.readyMs,
      skipped: r.skipped,
      plots: r.plots.map((p) => {
        const box = document.querySelector(`[data-plot="${p.id}"]`);
        // Observable Plot draws each mark as a <g aria-label="line|dot|area|bar|..."> with shapes inside
        const marks = box ? box.querySelectorAll('svg g[aria-label] path, svg g[aria-label] circle, svg g[aria-label] rect').length : 0;
        return { id: p.id, points: p.points, marks, ms: p.ms };
      }),
    };
  });
  for (const e of errors) fail(`${file}: page error: ${e}`);
  for (const u of requests) fail(`${file}: fetched ${u} (a report must open offline)`);
  for (const p of state.plots) {
    if (!(p.points > 0)) fail(`${file}: plot ${p.id} has no data`);
    if (!(p.marks > 0)) fail(`${file}: plot ${p.id} drew no marks`);
  }
  const drawn = new Set(state.plots.map((p) => p.id));
  for (const id of args.expect) if (!drawn.has(id)) fail(`${file}: expected plot ${id} is missing (${JSON.stringify(state.skipped)})`);
  if (state.readyMs > args.maxLoadMs) fail(`${file}: ready after ${state.readyMs.toFixed(0)} ms, more than ${args.maxLoadMs}`);
  fs.mkdirSync(args.artifacts, { recursive: true });
  const shot = path.join(args.artifacts, `${name}.png`);
  await page.screenshot({ path: shot, fullPage: true });
  console.log(
    `${file}: ${(bytes / 1e6).toFixed(2)} MB, ready ${state.readyMs.toFixed(0)} ms after navigation (${wallMs} ms wall), ` +
      `${state.plots.length} plots (${state.plots.map((p) => `${p.id}:${p.points}:${Math.round(p.ms)}ms`).join(" ")}), ` +
      `skipped ${state.skipped.map((s) => s.id).join(" ") || "none"}; screenshot ${shot}`
  );
  await page.close();
}

async function main() {
  const args = parseArgs(process.argv.slice(2));
  let failures = 0;
  const fail = (msg) => {
    ++failures;
    console.error(`FAIL ${msg}`);
  };
  const browser = await chromium.launch({
    executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
    args: ["--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage"],
  });
  try {
    for (const f of args.reports) await checkReport(browser, f, args, fail);
  } finally {
    await browser.close();
  }
  console.log(`${args.reports.length - Math.min(failures, args.reports.length)} passed, ${failures} failed`);
  process.exit(failures ? 1 : 0);
}

main().catch((e) => {
  console.error(`FAIL ${e.stack || e}`);
  process.exit(1);
});
