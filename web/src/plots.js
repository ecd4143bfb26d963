// Live curves against physical time (uPlot): one small plot per quantity, fed point by point.
import uPlot from 'uplot';
import { el } from './format.js';

// Ticks of values from 1e-9 to 1e9: exponents where plain digits would round to 0.
const tick = (v) => (v == null ? '' : v === 0 ? '0' : Math.abs(v) < 1e-2 || Math.abs(v) >= 1e5 ? v.toExponential(0) : String(+v.toPrecision(3)));

export class Curve {
  constructor(container, title, unit, { log = false } = {}) {
    this.x = [];
    this.y = [];
    this.box = el('div', { class: 'plot' });
    container.append(this.box);
    const width = Math.max(280, Math.min(420, container.getBoundingClientRect().width / 3 - 16 || 380));
    this.plot = new uPlot({
      title: unit ? `${title} (${unit})` : title,
      width,
      height: 200,
      scales: { x: { time: false }, y: log ? { distr: 3 } : {} },
      axes: [{ label: 'physical time (s)' }, { label: unit, size: 70, values: (u, splits) => splits.map(tick) }],
      series: [{ label: 't (s)' }, { label: title, stroke: '#1f77b4', width: 1.5 }],
      legend: { show: false },
    }, [this.x, this.y], this.box);
    this.pending = false;
  }
  add(x, y) {
    if (!Number.isFinite(x) || !Number.isFinite(y)) return;
    this.x.push(x);
    this.y.push(y);
    if (this.pending) return;
    this.pending = true;
    requestAnimationFrame(() => {
      this.pending = false;
      this.plot.setData([this.x, this.y]);
    });
  }
}
