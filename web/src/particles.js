// The live particle view: points coloured by phase, |velocity|, pressure or density, a colour
// bar naming the quantity and its unit, walls shown or hidden, zoom (wheel) and pan (drag) with
// the duct's aspect kept (one scale for both axes; double-click fits it again). WebGL through
// three.js; a 2D canvas where the browser has no WebGL.
import { BufferAttribute, BufferGeometry, LinearSRGBColorSpace, OrthographicCamera, Points, PointsMaterial, Scene, WebGLRenderer } from 'three';
import { BUFFER_COLOUR, PHASE_COLOURS, WALL_COLOUR, cssViridis, viridis } from './colormap.js';
import { el, si } from './format.js';

export const QUANTITIES = {
  phase: { label: 'phase', unit: '' },
  speed: { label: '|velocity|', unit: 'm/s' },
  pressure: { label: 'pressure', unit: 'Pa' },
  density: { label: 'density', unit: 'kg/m³' },
};
const AXIS = ['x', 'y', 'z'];

export class ParticleView {
  // `phaseNames`: the fluids by phase index (the job's phaseNames), for the legend.
  constructor(container, phaseNames = []) {
    this.phaseNames = phaseNames;
    this.quantity = 'phase';
    this.walls = true;
    this.frame = null;
    this.view = null;  // { cx, cy, scale: pixels per metre }
    this.canvas = el('canvas', { class: 'particles', 'data-testid': 'particles' });
    this.bar = el('canvas', { class: 'colour-bar', width: 90, height: 260, 'data-testid': 'colour-bar' });
    this.status = el('div', { class: 'muted view-status' });
    container.append(el('div', { class: 'particle-wrap' }, this.canvas, this.bar), this.status);
    try {
      this.renderer = new WebGLRenderer({ canvas: this.canvas, antialias: false, preserveDrawingBuffer: true });
      this.renderer.setClearColor(0xffffff, 1);
      this.renderer.outputColorSpace = LinearSRGBColorSpace;  // the colours as given, as the 2D canvas and the colour bar draw them
      this.scene = new Scene();
      this.camera = new OrthographicCamera(-1, 1, 1, -1, -10, 10);
      this.geometry = new BufferGeometry();
      this.material = new PointsMaterial({ size: 2, sizeAttenuation: false, vertexColors: true });
      this.scene.add(new Points(this.geometry, this.material));
      this.mode = 'webgl';
    } catch {
      this.renderer = null;
      this.ctx = this.canvas.getContext('2d');
      this.mode = '2d';
    }
    this.canvas.dataset.renderer = this.mode;
    this.#interact();
    new ResizeObserver(() => this.#resize()).observe(this.canvas);
  }

  setFrame(frame) {
    this.frame = frame;
    this.#rebuild();
  }
  setQuantity(q) {
    this.quantity = q;
    this.#rebuild();
  }
  setWalls(show) {
    this.walls = show;
    this.#rebuild();
  }
  fit() {
    this.view = null;
    this.#draw();
  }

  // The two axes drawn: x and y in 2D; in 3D the two of widest extent.
  #axes() {
    const f = this.frame, lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
    for (let i = 0; i < f.n; ++i)
      for (let d = 0; d < 3; ++d) {
        const x = f.position[3 * i + d];
        if (x < lo[d]) lo[d] = x;
        if (x > hi[d]) hi[d] = x;
      }
    const ext = [0, 1, 2].map((d) => hi[d] - lo[d]);
    const axes = ext[2] > 0 ? [0, 1, 2].sort((a, b) => ext[b] - ext[a]).slice(0, 2).sort() : [0, 1];
    return { axes, lo, hi };
  }

  #rebuild() {
    const f = this.frame;
    if (!f) return;
    const { axes, lo, hi } = this.#axes();
    this.axes = axes;
    this.bounds = { x0: lo[axes[0]], x1: hi[axes[0]], y0: lo[axes[1]], y1: hi[axes[1]] };
    const values = this.quantity === 'phase' ? null : f[this.quantity];
    let vmin = Infinity, vmax = -Infinity, visible = 0;
    for (let i = 0; i < f.n; ++i) {
      if (f.kind[i] === 0 && !this.walls) continue;
      ++visible;
      if (values && f.kind[i] === 1) {
        const v = values[i];
        if (v < vmin) vmin = v;
        if (v > vmax) vmax = v;
      }
    }
    if (!(vmax > vmin)) vmax = vmin + (Number.isFinite(vmin) ? Math.abs(vmin) * 1e-6 + 1e-12 : 1), vmin = Number.isFinite(vmin) ? vmin : 0;
    const pos = new Float32Array(3 * visible), col = new Float32Array(3 * visible);
    let k = 0;
    for (let i = 0; i < f.n; ++i) {
      const kind = f.kind[i];
      if (kind === 0 && !this.walls) continue;
      pos[3 * k] = f.position[3 * i + axes[0]];
      pos[3 * k + 1] = f.position[3 * i + axes[1]];
      const c = kind === 0 ? WALL_COLOUR : kind !== 1 ? BUFFER_COLOUR : null;
      if (c) col.set(c, 3 * k);
      else if (values) viridis((values[i] - vmin) / (vmax - vmin), col, 3 * k);
      else col.set(PHASE_COLOURS[f.phase ? f.phase[i] & 1 : 0], 3 * k);
      ++k;
    }
    this.points = { pos, col, count: visible };
    this.range = { vmin, vmax };
    // A point covers the area its particles share: the box's area over their number.
    const area = Math.max(1e-30, (this.bounds.x1 - this.bounds.x0) * (this.bounds.y1 - this.bounds.y0));
    this.spacing = Math.sqrt(area / Math.max(1, visible));
    if (this.renderer) {
      this.geometry.setAttribute('position', new BufferAttribute(pos, 3));
      this.geometry.setAttribute('color', new BufferAttribute(col, 3));
      this.geometry.computeBoundingSphere();
    }
    this.#colourBar();
    this.status.textContent = `t = ${si(f.time, 's', 4)} · frame ${f.index} · ${visible.toLocaleString()} of ${f.total.toLocaleString()} particles drawn · ${AXIS[axes[0]]}–${AXIS[axes[1]]} plane · ${this.mode === 'webgl' ? 'WebGL' : '2D canvas'}`;
    this.#draw();
  }

  #colourBar() {
    const g = this.bar.getContext('2d'), W = this.bar.width, H = this.bar.height;
    g.clearRect(0, 0, W, H);
    g.fillStyle = '#222';
    g.font = '12px sans-serif';
    const q = QUANTITIES[this.quantity];
    if (this.quantity === 'phase') {
      g.fillText('phase', 4, 14);
      const kinds = new Set(this.frame.kind);
      const name = (k) => this.phaseNames[k] || (this.frame.phase ? `phase ${k}` : 'fluid');
      const rows = (this.frame.phase ? [[name(0), PHASE_COLOURS[0]], [name(1), PHASE_COLOURS[1]]] : [[name(0), PHASE_COLOURS[0]]])
        .concat(kinds.has(0) ? [['wall', WALL_COLOUR]] : [], [...kinds].some((k) => k > 1) ? [['buffer', BUFFER_COLOUR]] : []);
      rows.forEach(([name, c], i) => {
        g.fillStyle = `rgb(${c.map((x) => Math.round(255 * x)).join(',')})`;
        g.fillRect(4, 26 + 22 * i, 14, 14);
        g.fillStyle = '#222';
        g.fillText(name, 24, 38 + 22 * i);
      });
      return;
    }
    g.fillText(q.label, 4, 14);
    g.fillText(`(${q.unit})`, 4, 28);
    const top = 40, h = H - top - 10;
    for (let y = 0; y < h; ++y) {
      g.fillStyle = cssViridis(1 - y / (h - 1));
      g.fillRect(4, top + y, 16, 1);
    }
    g.fillStyle = '#222';
    const { vmin, vmax } = this.range;
    for (const t of [0, 0.25, 0.5, 0.75, 1]) g.fillText(si(vmax - t * (vmax - vmin), '', 3), 24, top + 4 + t * (h - 1));
  }

  #resize() {
    const r = this.canvas.getBoundingClientRect();
    const w = Math.max(1, Math.round(r.width)), h = Math.max(1, Math.round(r.height));
    if (this.renderer) {
      this.renderer.setPixelRatio(window.devicePixelRatio || 1);
      this.renderer.setSize(w, h, false);
    } else {
      this.canvas.width = w;
      this.canvas.height = h;
    }
    this.#draw();
  }

  #size() {
    const r = this.canvas.getBoundingClientRect();
    return { w: Math.max(1, r.width), h: Math.max(1, r.height) };
  }

  #draw() {
    if (!this.points || !this.bounds) return;
    const { w, h } = this.#size();
    const b = this.bounds;
    if (!this.view) {
      const pad = 1.04;
      const scale = Math.min(w / ((b.x1 - b.x0) * pad || 1), h / ((b.y1 - b.y0) * pad || 1));
      this.view = { cx: (b.x0 + b.x1) / 2, cy: (b.y0 + b.y1) / 2, scale };
    }
    const { cx, cy, scale } = this.view;
    const size = Math.max(1.5, Math.min(32, this.spacing * scale * 1.35));
    if (this.renderer) {
      this.camera.left = cx - w / 2 / scale;
      this.camera.right = cx + w / 2 / scale;
      this.camera.top = cy + h / 2 / scale;
      this.camera.bottom = cy - h / 2 / scale;
      this.camera.updateProjectionMatrix();
      this.material.size = size * (window.devicePixelRatio || 1);
      this.renderer.render(this.scene, this.camera);
      return;
    }
    const g = this.ctx, W = this.canvas.width, H = this.canvas.height;
    g.fillStyle = '#fff';
    g.fillRect(0, 0, W, H);
    const { pos, col, count } = this.points, s = Math.max(1, Math.round(size));
    for (let k = 0; k < count; ++k) {
      const x = (pos[3 * k] - cx) * scale + W / 2, y = H / 2 - (pos[3 * k + 1] - cy) * scale;
      if (x < -s || y < -s || x > W || y > H) continue;
      g.fillStyle = `rgb(${Math.round(255 * col[3 * k])},${Math.round(255 * col[3 * k + 1])},${Math.round(255 * col[3 * k + 2])})`;
      g.fillRect(x - s / 2, y - s / 2, s, s);
    }
  }

  #interact() {
    this.canvas.addEventListener('wheel', (e) => {
      if (!this.view) return;
      e.preventDefault();
      const r = this.canvas.getBoundingClientRect();
      const mx = e.clientX - r.left - r.width / 2, my = r.height / 2 - (e.clientY - r.top);
      const k = Math.exp(-e.deltaY * 0.0015);
      const { cx, cy, scale } = this.view;
      // The point under the cursor stays put.
      const wx = cx + mx / scale, wy = cy + my / scale;
      this.view = { scale: scale * k, cx: wx - mx / (scale * k), cy: wy - my / (scale * k) };
      this.#draw();
    }, { passive: false });
    let drag = null;
    this.canvas.addEventListener('pointerdown', (e) => {
      if (!this.view) return;
      drag = { x: e.clientX, y: e.clientY, cx: this.view.cx, cy: this.view.cy };
      this.canvas.setPointerCapture(e.pointerId);
    });
    this.canvas.addEventListener('pointermove', (e) => {
      if (!drag) return;
      this.view.cx = drag.cx - (e.clientX - drag.x) / this.view.scale;
      this.view.cy = drag.cy + (e.clientY - drag.y) / this.view.scale;
      this.#draw();
    });
    this.canvas.addEventListener('pointerup', () => (drag = null));
    this.canvas.addEventListener('dblclick', () => this.fit());
  }
}
