// Small SVG scatter plots: the flow-pattern map and a study's convergence plots. SVG, not a
// canvas: every point is an element a reader can hover (its <title>) and follow (its link).
const NS = 'http://www.w3.org/2000/svg';

export function svg(tag, attrs = {}, ...children) {
  const e = document.createElementNS(NS, tag);
  for (const [k, v] of Object.entries(attrs)) if (v !== undefined && v !== null) e.setAttribute(k, String(v));
  for (const c of children.flat()) if (c) e.append(c instanceof Node ? c : document.createTextNode(String(c)));
  return e;
}

function niceTicks(lo, hi, n = 5) {
  const span = hi - lo || Math.abs(hi) || 1;
  const step0 = span / n, mag = 10 ** Math.floor(Math.log10(step0));
  const step = [1, 2, 5, 10].map((m) => m * mag).find((s) => s >= step0) || 10 * mag;
  const out = [];
  for (let t = Math.ceil(lo / step) * step; t <= hi + step * 1e-9; t += step) out.push(+t.toPrecision(12));
  return out;
}

function logTicks(lo, hi) {
  const out = [];
  for (let k = Math.floor(Math.log10(lo)); k <= Math.ceil(Math.log10(hi)); ++k)
    for (const m of [1, 2, 5]) {
      const t = m * 10 ** k;
      if (t >= lo * 0.999 && t <= hi * 1.001) out.push(t);
    }
  if (out.length >= 2) return out;
  // Less than a factor 5 across: three ticks spread evenly in log, to two digits.
  return [0.15, 0.5, 0.85].map((f) => +(lo * (hi / lo) ** f).toPrecision(2));
}

const fmt = (t) => (Math.abs(t) >= 1e4 || (Math.abs(t) < 1e-2 && t !== 0) ? t.toExponential(0) : String(+t.toPrecision(3)));

// An axis that maps data to pixels: log when asked and every value is > 0.
export function axis(values, from, to, log) {
  let lo = Math.min(...values), hi = Math.max(...values);
  log = log && lo > 0;
  if (log) {
    if (hi / lo < 1.5) (lo /= 1.4), (hi *= 1.4);
    else (lo /= 1.25), (hi *= 1.25);
    const a = Math.log10(lo), b = Math.log10(hi);
    return { log, lo, hi, ticks: logTicks(lo, hi), px: (v) => from + ((Math.log10(v) - a) / (b - a)) * (to - from) };
  }
  const pad = (hi - lo) * 0.1 || Math.abs(hi) * 0.2 || 1;
  lo -= pad;
  hi += pad;
  return { log, lo, hi, ticks: niceTicks(lo, hi), px: (v) => from + ((v - lo) / (hi - lo)) * (to - from) };
}

// The frame: axes with ticks and titles; returns the <svg> and the two axes.
export function plotFrame({ xs, ys, xLabel, yLabel, xLog, yLog, width = 640, height = 420, title }) {
  const m = { l: 78, r: 190, t: 34, b: 56 };
  const X = axis(xs, m.l, width - m.r, xLog), Y = axis(ys, height - m.b, m.t, yLog);
  const g = svg('svg', { viewBox: `0 0 ${width} ${height}`, width, height, class: 'svgplot', role: 'img', 'aria-label': title || `${yLabel} against ${xLabel}` });
  if (title) g.append(svg('text', { x: m.l, y: 20, class: 'title' }, title));
  g.append(svg('rect', { x: m.l, y: m.t, width: width - m.l - m.r, height: height - m.t - m.b, class: 'frame' }));
  for (const t of X.ticks) {
    const x = X.px(t);
    g.append(svg('line', { x1: x, x2: x, y1: m.t, y2: height - m.b, class: 'grid' }), svg('text', { x, y: height - m.b + 16, 'text-anchor': 'middle' }, fmt(t)));
  }
  for (const t of Y.ticks) {
    const y = Y.px(t);
    g.append(svg('line', { x1: m.l, x2: width - m.r, y1: y, y2: y, class: 'grid' }), svg('text', { x: m.l - 6, y: y + 4, 'text-anchor': 'end' }, fmt(t)));
  }
  g.append(svg('text', { x: (m.l + width - m.r) / 2, y: height - 14, 'text-anchor': 'middle', class: 'label' }, xLabel));
  g.append(svg('text', { x: 16, y: (m.t + height - m.b) / 2, 'text-anchor': 'middle', class: 'label', transform: `rotate(-90 16 ${(m.t + height - m.b) / 2})` }, yLabel));
  return { g, X, Y, legendX: width - m.r + 14, legendY: m.t + 8 };
}

// Least-squares slope of log y against log x.
export function logSlope(xs, ys) {
  const lx = xs.map(Math.log), ly = ys.map(Math.log), n = lx.length;
  const mx = lx.reduce((a, b) => a + b, 0) / n, my = ly.reduce((a, b) => a + b, 0) / n;
  let sxy = 0, sxx = 0;
  for (let i = 0; i < n; ++i) (sxy += (lx[i] - mx) * (ly[i] - my)), (sxx += (lx[i] - mx) ** 2);
  return sxx > 0 ? sxy / sxx : NaN;
}
