// The local east/north plane on the canvas: east to the right, north up, metres. Fits itself to the MAVs until the
// user zooms (wheel) or pans (drag); a grid with a round spacing in metres is drawn under everything.
export class Plane {
  constructor(canvas) {
    this.canvas = canvas;
    this.ctx = canvas.getContext('2d', { alpha: false });
    this.bounds = null;  // [minE, maxE, minN, maxN] of everything seen
    this.user = false;   // the user zoomed or panned: stop fitting
    this.scale = 1;      // px per metre
    this.cx = 0;         // the metre point at the canvas centre
    this.cy = 0;
    this.dragged = false;
    canvas.addEventListener('wheel', (ev) => {
      ev.preventDefault();
      const k = Math.exp(-ev.deltaY * 0.001);
      const r = canvas.getBoundingClientRect();
      const mx = this.ex(ev.clientX - r.left), my = this.ny(ev.clientY - r.top);
      this.scale *= k;
      this.cx = mx - (mx - this.cx) / k;
      this.cy = my - (my - this.cy) / k;
      this.user = true;
    }, { passive: false });
    let drag = null;
    canvas.addEventListener('mousedown', (ev) => { drag = { x: ev.clientX, y: ev.clientY, cx: this.cx, cy: this.cy }; this.dragged = false; });
    window.addEventListener('mousemove', (ev) => {
      if (!drag) return;
      const dx = ev.clientX - drag.x, dy = ev.clientY - drag.y;
      if (Math.abs(dx) + Math.abs(dy) > 3) { this.dragged = true; this.user = true; }
      this.cx = drag.cx - dx / this.scale;
      this.cy = drag.cy + dy / this.scale;
    });
    window.addEventListener('mouseup', () => { drag = null; });
    canvas.addEventListener('dblclick', () => { this.user = false; });
  }

  // grows the fitted area to hold these positions
  include(east, north) {
    let b = this.bounds;
    for (let i = 0; i < east.length; i++) {
      const e = east[i], n = north[i];
      if (!b) b = this.bounds = [e, e, n, n];
      if (e < b[0]) b[0] = e;
      if (e > b[1]) b[1] = e;
      if (n < b[2]) b[2] = n;
      if (n > b[3]) b[3] = n;
    }
  }

  begin() {
    const c = this.canvas, dpr = window.devicePixelRatio || 1;
    const w = Math.max(1, Math.floor(c.clientWidth * dpr)), h = Math.max(1, Math.floor(c.clientHeight * dpr));
    if (c.width !== w || c.height !== h) { c.width = w; c.height = h; }
    this.w = c.clientWidth;
    this.h = c.clientHeight;
    this.ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    this.ctx.fillStyle = '#11161c';
    this.ctx.fillRect(0, 0, this.w, this.h);
    if (!this.user && this.bounds) {
      const [e0, e1, n0, n1] = this.bounds;
      const span = Math.max(e1 - e0, n1 - n0, 20) * 1.15 + 10;
      this.scale = Math.min(this.w, this.h) / span;
      this.cx = (e0 + e1) / 2;
      this.cy = (n0 + n1) / 2;
    }
  }

  x(east) { return (east - this.cx) * this.scale + this.w / 2; }
  y(north) { return this.h / 2 - (north - this.cy) * this.scale; }
  ex(px) { return (px - this.w / 2) / this.scale + this.cx; }
  ny(py) { return (this.h / 2 - py) / this.scale + this.cy; }

  grid() {
    const ctx = this.ctx;
    const raw = 80 / this.scale;  // about 80 px between lines
    const p = Math.pow(10, Math.floor(Math.log10(raw)));
    const step = [1, 2, 5, 10].map((m) => m * p).find((s) => s >= raw);
    const e0 = Math.floor(this.ex(0) / step) * step, e1 = this.ex(this.w);
    const n0 = Math.floor(this.ny(this.h) / step) * step, n1 = this.ny(0);
    ctx.strokeStyle = '#222b34';
    ctx.lineWidth = 1;
    ctx.beginPath();
    for (let e = e0; e <= e1; e += step) { const x = Math.round(this.x(e)) + 0.5; ctx.moveTo(x, 0); ctx.lineTo(x, this.h); }
    for (let n = n0; n <= n1; n += step) { const y = Math.round(this.y(n)) + 0.5; ctx.moveTo(0, y); ctx.lineTo(this.w, y); }
    ctx.stroke();
    ctx.fillStyle = '#5d6b78';
    ctx.font = '10px system-ui, sans-serif';
    const fmt = (v) => `${Math.abs(v) < 1e-9 ? 0 : +v.toFixed(3)} m`;
    for (let e = e0; e <= e1; e += step) ctx.fillText(fmt(e), this.x(e) + 3, this.h - 4);
    for (let n = n0; n <= n1; n += step) ctx.fillText(fmt(n), 3, this.y(n) - 3);
    ctx.fillText('east →   north ↑', this.w - 90, 12);
  }
}
