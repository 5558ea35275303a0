// The run report's page (skyweave report): draws the data the program embedded in #skyweave-data
// (src/analysis/report_data.cpp writes it) with Observable Plot. Opens from disk: nothing is fetched.
// window.skyweaveReport lists every plot drawn with its number of data points, and every plot skipped and why,
// for the browser test (tests/web/report_test.js).
import * as Plot from "@observablehq/plot";

const data = JSON.parse(document.getElementById("skyweave-data").textContent);
const report = { plots: [], skipped: [], ready: false, readyMs: 0 };
window.skyweaveReport = report;

const root = document.getElementById("report");
const WIDTH = 900;
const FEW_MAVS = 10; // up to this many, every MAV is drawn; above it, the swarm's bands and the selected MAVs

function el(tag, attrs = {}, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  for (const c of children) e.append(c);
  return e;
}

// One titled section per plot; draw() fills it again whenever the MAV selection changes.
const redraws = [];
function plotSection(id, title, note, draw) {
  const box = el("div", { class: "plot", "data-plot": id });
  const sec = el("section", { id }, el("h3", {}, title), note ? el("p", { class: "note" }, note) : "", box);
  root.append(sec);
  const entry = { id, title, points: 0, ms: 0 };
  report.plots.push(entry);
  const redraw = () => {
    const t0 = performance.now();
    const { figure, points } = draw();
    box.replaceChildren(figure);
    entry.points = points;
    entry.ms = performance.now() - t0;
  };
  redraw();
  redraws.push(redraw);
}
function skipped(id, title, reason) {
  report.skipped.push({ id, reason });
  root.append(el("section", { id, class: "skipped" }, el("h3", {}, title), el("p", { class: "note" }, reason)));
}
function heading(text) {
  root.append(el("h2", {}, text));
}

const mavs = data.mavs;
const label = (i) => `MAV ${mavs[i]}`;

// ---- header and MAV selection ----
document.title = `skyweave report: ${data.scenario}`;
const net = data.network;
root.append(
  el("h1", {}, `Run report: ${data.scenario}`),
  el(
    "p",
    { class: "meta" },
    `${data.run_dir} · ${mavs.length} MAVs · ${data.sim_time_s.toFixed(1)} s simulated · network ` +
      Object.entries(data.network_settings)
        .map(([k, v]) => `${k}=${v}`)
        .join(" ")
  )
);
let selected = mavs.length <= FEW_MAVS ? mavs.map((_, i) => i) : [0, 1, 2].filter((i) => i < mavs.length);
const picker = el("select", { multiple: "", size: String(Math.min(8, Math.max(2, mavs.length))), id: "mav-picker" });
mavs.forEach((id, i) => {
  const o = el("option", { value: String(i) }, `MAV ${id}`);
  o.selected = selected.includes(i);
  picker.append(o);
});
picker.addEventListener("change", () => {
  selected = [...picker.selectedOptions].map((o) => Number(o.value));
  redraws.forEach((r) => r());
});
root.append(
  el(
    "div",
    { class: "picker" },
    el("label", { for: "mav-picker" }, "MAVs drawn (Ctrl/Shift-click for several): "),
    picker,
    el("span", { class: "note" }, mavs.length > FEW_MAVS ? " Shaded: the whole swarm (min–max, 10th–90th percentile, median)." : "")
  )
);

// Room for labels of large numbers (bytes on the air) left and for bar labels right.
const plot = (options) => Plot.plot({ marginLeft: 64, marginRight: 48, ...options });

// Flattens per-MAV series into one table with a z channel, for one line per MAV.
function flat(indices, xsOf, ysOf) {
  const x = [], y = [], z = [];
  for (const i of indices) {
    const xs = xsOf(i), ys = ysOf(i);
    for (let j = 0; j < xs.length; ++j) {
      x.push(xs[j]);
      y.push(ys[j]);
      z.push(label(i));
    }
  }
  return { x, y, z, n: x.length };
}

// ---- timeline ----
heading("Flight");
const ev = data.events;
plotSection("timeline", "Event timeline", `${ev.t.length} events; hover a dot for its detail`, () => {
  const typeOf = ev.type.map((k) => ev.types[k]);
  const text = ev.t.map((t, i) => `${t.toFixed(3)} s MAV ${ev.mav[i]} ${typeOf[i]} ${ev.detail[i]}`);
  const figure = plot({
    width: WIDTH,
    height: Math.min(600, 120 + 14 * Math.min(mavs.length, 30)),
    x: { label: "time (s)" },
    y: { label: "MAV", tickFormat: "d" },
    color: { legend: true },
    marks: [Plot.dot(ev.t, { x: ev.t, y: ev.mav, fill: typeOf, r: 3, title: text }), Plot.frame({ strokeOpacity: 0.2 })],
  });
  return { figure, points: ev.t.length };
});
const table = el("table", { class: "events" });
const tableNote = el("p", { class: "note" });
root.append(el("section", { id: "event-table" }, el("h3", {}, "Events of the selected MAVs"), tableNote, table));
const TABLE_ROWS = 500;
function fillTable() {
  const chosen = new Set(selected.map((i) => mavs[i]));
  const rows = [];
  for (let i = 0; i < ev.t.length; ++i) if (chosen.has(ev.mav[i])) rows.push(i);
  table.replaceChildren(el("tr", {}, el("th", {}, "time (s)"), el("th", {}, "MAV"), el("th", {}, "event"), el("th", {}, "detail")));
  for (const i of rows.slice(0, TABLE_ROWS))
    table.append(
      el("tr", {}, el("td", {}, ev.t[i].toFixed(4)), el("td", {}, String(ev.mav[i])), el("td", {}, ev.types[ev.type[i]]), el("td", {}, ev.detail[i]))
    );
  tableNote.textContent =
    rows.length > TABLE_ROWS ? `first ${TABLE_ROWS} of ${rows.length} events (all are in the timeline above)` : `${rows.length} events`;
}
fillTable();
redraws.push(fillTable);

// ---- altitude, speed, energy ... vs time ----
function quantitySection(q) {
  const id = q.column ? `col-${q.name}` : `q-${q.name}`;
  const note = q.column ? "telemetry.csv column" : "";
  plotSection(id, `${q.label} vs time`, note, () => {
    const marks = [];
    let points = 0;
    const b = q.band;
    if (mavs.length > FEW_MAVS) {
      marks.push(
        Plot.areaY(b.t, { x: b.t, y1: b.min, y2: b.max, fill: "steelblue", fillOpacity: 0.15 }),
        Plot.areaY(b.t, { x: b.t, y1: b.p10, y2: b.p90, fill: "steelblue", fillOpacity: 0.3 }),
        Plot.line(b.t, { x: b.t, y: b.median, stroke: "steelblue", strokeDasharray: "4 2" })
      );
      points += b.t.length;
    }
    const f = flat(selected, (i) => q.mavs[i].t, (i) => q.mavs[i].v);
    marks.push(Plot.line(f.x, { x: f.x, y: f.y, z: f.z, stroke: f.z }));
    points += f.n;
    const figure = plot({
      width: WIDTH,
      height: 300,
      x: { label: "time (s)" },
      y: { label: q.label, grid: true },
      color: { legend: f.n > 0 && selected.length <= 20 },
      marks,
    });
    return { figure, points };
  });
}
for (const q of data.quantities) quantitySection(q);
const energyNames = ["current_a", "energy_j"];
for (const name of energyNames)
  if (!data.quantities.some((q) => q.column && q.name === name))
    skipped(`col-${name}`, `${name} vs time`, `this run's telemetry.csv has no ${name} column`);

// ---- paths ----
function extent(values) {
  let lo = Infinity, hi = -Infinity;
  for (const v of values) if (v !== null) (lo = Math.min(lo, v)), (hi = Math.max(hi, v));
  return lo <= hi ? [lo, hi] : [0, 1];
}
plotSection("paths", "Paths on the east/north plane", "metres from the first MAV's first position; grey: every MAV", () => {
  const all = flat(mavs.map((_, i) => i), (i) => data.paths[i].east, (i) => data.paths[i].north);
  const f = flat(selected, (i) => data.paths[i].east, (i) => data.paths[i].north);
  const starts = selected.map((i) => [data.paths[i].east[0], data.paths[i].north[0], label(i)]);
  // equal metres on both axes: a square around the paths' bounding box
  const [e0, e1] = extent(all.x), [n0, n1] = extent(all.y);
  const half = Math.max(e1 - e0, n1 - n0, 1) * 0.55;
  const [ce, cn] = [(e0 + e1) / 2, (n0 + n1) / 2];
  const figure = plot({
    width: 640,
    height: 640,
    x: { label: "east (m)", grid: true, domain: [ce - half, ce + half] },
    y: { label: "north (m)", grid: true, domain: [cn - half, cn + half] },
    color: { legend: selected.length <= 20 && f.n > 0 },
    marks: [
      Plot.line(all.x, { x: all.x, y: all.y, z: all.z, stroke: "#bbb", strokeWidth: 0.7 }),
      Plot.line(f.x, { x: f.x, y: f.y, z: f.z, stroke: f.z, strokeWidth: 1.5 }),
      Plot.dot(starts, { x: (d) => d[0], y: (d) => d[1], stroke: (d) => d[2], symbol: "square" }),
    ],
  });
  return { figure, points: all.n };
});

// ---- network ----
heading("Network");
const netPlots = ["by-distance", "by-rss", "stops", "over-time", "app-traffic", "air-traffic", "delay-cdf", "losses"];
if (!net) {
  for (const id of netPlots) skipped(id, id, "this run sent no packets (packets.csv is empty)");
} else {
  const binsPlot = (bins, xlabel) => () => {
    const title = bins.x.map((x, i) => `${x}: ${bins.delivered[i]} of ${bins.sent[i]} delivered`);
    const figure = plot({
      width: WIDTH,
      height: 280,
      x: { label: xlabel },
      y: { label: "delivery ratio", domain: [0, 1], grid: true },
      marks: [
        Plot.line(bins.x, { x: bins.x, y: bins.ratio, stroke: "steelblue" }),
        Plot.dot(bins.x, { x: bins.x, y: bins.ratio, r: 3, fill: "steelblue", title }),
      ],
    });
    return { figure, points: bins.x.length };
  };
  plotSection("by-distance", "Packet delivery vs distance", "every packet and intended receiver, by sender–receiver distance", binsPlot(net.by_distance, "distance (m)"));
  if (net.by_rss)
    plotSection(
      "by-rss",
      "Packet delivery vs RSS",
      net.by_rss.unbinned ? `${net.by_rss.unbinned} packets carried no RSS (never decoded) and are not in this plot` : "",
      binsPlot(net.by_rss, "RSS (dBm)")
    );
  else skipped("by-rss", "Packet delivery vs RSS", "this network model reports no RSS (range model)");
  if (net.stops) {
    const s = net.stops;
    plotSection("stops", "Packets received per stop vs distance and RSS (node-to-node)", `${s.sent.length} stops`, () => {
      const withRss = s.mean_rss_dbm.map((r, i) => i).filter((i) => s.mean_rss_dbm[i] !== null);
      const byD = plot({
        width: WIDTH / 2 - 10,
        height: 280,
        x: { label: "distance (m)" },
        y: { label: "packets received", grid: true },
        marks: [Plot.line(s.distance_m, { x: s.distance_m, y: s.received, stroke: "steelblue" }), Plot.dot(s.distance_m, { x: s.distance_m, y: s.received, fill: "steelblue" })],
      });
      const byR = plot({
        width: WIDTH / 2 - 10,
        height: 280,
        x: { label: "mean RSS (dBm)" },
        y: { label: "packets received", grid: true },
        marks: [Plot.dot(withRss, { x: (i) => s.mean_rss_dbm[i], y: (i) => s.received[i], fill: "darkorange" })],
      });
      return { figure: el("div", { class: "pair" }, byD, byR), points: s.sent.length };
    });
  } else skipped("stops", "Packets received per stop (node-to-node)", "not a node-to-node run (no stop_begin events)");
  plotSection("over-time", "Delivery over time", "packets sent and delivered per bin of send time", () => {
    const o = net.over_time;
    const figure = plot({
      width: WIDTH,
      height: 280,
      x: { label: "send time (s)" },
      y: { label: "packets", grid: true, zero: true },
      color: { legend: true },
      marks: [
        Plot.line(o.x, { x: o.x, y: o.sent, stroke: () => "sent" }),
        Plot.line(o.x, { x: o.x, y: o.delivered, stroke: () => "delivered" }),
      ],
    });
    return { figure, points: o.x.length };
  });
  const tr = net.traffic;
  const xMav = { label: "MAV", type: "band", ticks: tr.mav.length > 40 ? [] : undefined };
  plotSection("app-traffic", "Application packets per MAV", "bars: packets sent (a broadcast counts once); black ticks: packets received", () => ({
    figure: plot({
      width: WIDTH,
      height: 280,
      x: xMav,
      y: { label: "packets", grid: true },
      marks: [
        Plot.barY(tr.mav, { x: tr.mav, y: tr.app_sent, fill: "steelblue" }),
        Plot.tickY(tr.mav, { x: tr.mav, y: tr.app_received, stroke: "black", strokeWidth: 2 }),
      ],
    }),
    points: tr.mav.length,
  }));
  if (tr.has_air)
    plotSection("air-traffic", "Traffic and routing overhead per MAV", "bytes each MAV put on the air, stacked: data (with retries and forwards) and routing control", () => {
      const x = [...tr.mav, ...tr.mav], y = [...tr.data_tx_bytes, ...tr.routing_tx_bytes];
      const kind = [...tr.mav.map(() => "data"), ...tr.mav.map(() => "routing")];
      const figure = plot({
        width: WIDTH,
        height: 280,
        x: xMav,
        y: { label: "bytes on the air", grid: true, tickFormat: "s" },
        color: { legend: true },
        marks: [Plot.barY(x, { x, y, fill: kind })],
      });
      return { figure, points: tr.mav.length };
    });
  else skipped("air-traffic", "Traffic and routing overhead per MAV", "this network model counts no on-air traffic (traffic.csv empty or absent)");
  const cdf = net.delay_cdf;
  if (cdf.delivered > 0)
    plotSection(
      "delay-cdf",
      "Delay CDF",
      `lost packets count as infinite delay: the curve ends at the delivery ratio, ${cdf.delivered} of ${cdf.sent} (${((100 * cdf.delivered) / cdf.sent).toFixed(1)} %)`,
      () => {
        const spread = cdf.delay_s[cdf.delay_s.length - 1] / Math.max(cdf.delay_s[0], 1e-9);
        const figure = plot({
          width: WIDTH,
          height: 300,
          x: { label: "delay (s)", type: spread > 100 && cdf.delay_s[0] > 0 ? "log" : "linear" },
          y: { label: "fraction of packets sent", domain: [0, 1], grid: true },
          marks: [
            Plot.line(cdf.delay_s, { x: cdf.delay_s, y: cdf.fraction, curve: "step-after", stroke: "steelblue" }),
            Plot.ruleY([cdf.delivered / cdf.sent], { stroke: "crimson", strokeDasharray: "3 3" }),
          ],
        });
        return { figure, points: cdf.delay_s.length };
      }
    );
  else skipped("delay-cdf", "Delay CDF", `no packet was delivered (${cdf.sent} sent)`);
  const lo = net.losses;
  if (lo.reason.length)
    plotSection("losses", "Loss reasons", "lost packet records by reason (packets.csv loss)", () => ({
      figure: plot({
        width: WIDTH,
        height: 60 + 28 * lo.reason.length,
        marginLeft: 120,
        x: { label: "packets", grid: true },
        y: { label: null },
        marks: [Plot.barX(lo.reason, { y: lo.reason, x: lo.packets, fill: "crimson" }), Plot.text(lo.reason, { y: lo.reason, x: lo.packets, text: lo.packets.map(String), dx: 14 })],
      }),
      points: lo.reason.length,
    }));
  else skipped("losses", "Loss reasons", "no packet was lost");
}

report.ready = true;
report.readyMs = performance.now();
document.body.dataset.ready = "1";
