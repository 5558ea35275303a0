// Radio links between MAVs from the packet records of the last few simulated seconds: one line per pair that
// exchanged packets, coloured by mean RSS (where the network model has a radio) or by delivery ratio, and a dot
// that travels along the line for each packet of the newest frame (white delivered, red lost halfway).
const WINDOW_S = 5;
const MAX_LINKS = 3000;
const MAX_DOTS = 600;
const DOT_LIFE_MS = 700;  // a dot's time from sender to receiver

function ramp(u) {  // 0 red .. 1 green
  const v = Math.max(0, Math.min(1, u));
  return `hsl(${Math.round(v * 120)}, 70%, 50%)`;
}
const BUCKETS = 6;

export class Links {
  constructor() { this.clear(); }
  clear() { this.packets = []; this.dots = []; this.stats = new Map(); }

  // live: append the frame's packets, forget those older than the window
  add(packets, t) {
    for (const p of packets) this.packets.push(p);
    let k = 0;
    while (k < this.packets.length && this.packets[k][0] < t - WINDOW_S) k++;
    if (k) this.packets.splice(0, k);
    this.newDots(packets);
    this.recount();
  }
  // replay: the frame carries the whole window
  replace(packets, t, windowS) {
    this.packets = packets;
    this.newDots(packets.filter((p) => p[0] > t - Math.min(windowS, 0.5)));
    this.recount();
  }

  newDots(packets) {
    const born = performance.now();
    for (const p of packets) {
      if (p[1] === p[2]) continue;
      this.dots.push({ src: p[1], dst: p[2], ok: p[3], born });
    }
    if (this.dots.length > MAX_DOTS) this.dots.splice(0, this.dots.length - MAX_DOTS);
  }

  recount() {
    const stats = new Map();
    for (const [, src, dst, ok, rss] of this.packets) {
      const key = src < dst ? src * 100000 + dst : dst * 100000 + src;
      let s = stats.get(key);
      if (!s) stats.set(key, (s = { a: Math.min(src, dst), b: Math.max(src, dst), ok: 0, n: 0, rss: 0, rssN: 0 }));
      s.n++;
      if (ok) s.ok++;
      if (ok && rss != null) { s.rss += rss; s.rssN++; }
    }
    this.stats = stats;
  }

  draw(plane, f, colourBy) {
    const ctx = plane.ctx;
    const paths = Array.from({ length: BUCKETS }, () => []);
    let drawn = 0;
    for (const s of this.stats.values()) {
      if (drawn++ >= MAX_LINKS) break;
      const ia = f.index.get(s.a), ib = f.index.get(s.b);
      if (ia === undefined || ib === undefined) continue;
      let u;
      if (colourBy === 'rss' && s.rssN) u = (s.rss / s.rssN + 95) / 45;  // -95 dBm red .. -50 dBm green
      else u = s.ok / s.n;
      paths[Math.round(Math.max(0, Math.min(1, u)) * (BUCKETS - 1))].push(ia, ib);
    }
    ctx.lineWidth = 1;
    ctx.globalAlpha = 0.5;
    paths.forEach((pairs, b) => {
      if (!pairs.length) return;
      ctx.strokeStyle = ramp(b / (BUCKETS - 1));
      ctx.beginPath();
      for (let k = 0; k < pairs.length; k += 2) {
        ctx.moveTo(plane.x(f.east[pairs[k]]), plane.y(f.north[pairs[k]]));
        ctx.lineTo(plane.x(f.east[pairs[k + 1]]), plane.y(f.north[pairs[k + 1]]));
      }
      ctx.stroke();
    });
    ctx.globalAlpha = 1;
  }

  drawPackets(plane, f, now) {
    const ctx = plane.ctx;
    const life = DOT_LIFE_MS;
    this.dots = this.dots.filter((d) => now - d.born < life);
    for (const ok of [1, 0]) {
      ctx.fillStyle = ok ? '#ffffff' : '#ff5252';
      ctx.beginPath();
      for (const d of this.dots) {
        if (d.ok !== ok) continue;
        const ia = f.index.get(d.src), ib = f.index.get(d.dst);
        if (ia === undefined || ib === undefined) continue;
        const u = Math.min((now - d.born) / life, ok ? 1 : 0.5);
        const x = plane.x(f.east[ia] + (f.east[ib] - f.east[ia]) * u);
        const y = plane.y(f.north[ia] + (f.north[ib] - f.north[ia]) * u);
        ctx.rect(x - 1.5, y - 1.5, 3, 3);
      }
      ctx.fill();
    }
  }
}
