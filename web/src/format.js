// Numbers as an engineer reads them, each with its unit.
export const num = (x) => Number(x ?? 0);

export function si(x, unit = '', digits = 3) {
  x = num(x);
  if (!Number.isFinite(x)) return '–';
  if (x === 0) return `0${unit ? ` ${unit}` : ''}`;
  const a = Math.abs(x);
  const s = a >= 1e5 || a < 1e-3 ? x.toExponential(digits - 1) : x.toPrecision(digits).replace(/\.?0+$/, (m) => (m.includes('.') ? '' : m));
  return unit ? `${s} ${unit}` : s;
}

export function count(x) {
  x = num(x);
  if (x >= 1e9) return `${(x / 1e9).toFixed(2)} G`;
  if (x >= 1e6) return `${(x / 1e6).toFixed(2)} M`;
  if (x >= 1e4) return `${(x / 1e3).toFixed(1)} k`;
  return String(Math.round(x));
}

export function duration(s) {
  s = num(s);
  if (!(s > 0)) return '–';
  if (s < 60) return `${s.toFixed(s < 10 ? 1 : 0)} s`;
  if (s < 3600) return `${Math.floor(s / 60)} min ${Math.round(s % 60)} s`;
  return `${Math.floor(s / 3600)} h ${Math.round((s % 3600) / 60)} min`;
}

export function when(ts) {
  if (!ts) return '–';
  const d = new Date(ts);
  return Number.isNaN(d.getTime()) ? '–' : d.toLocaleString();
}

export const stateName = (s) => (s || 'JOB_STATE_UNSPECIFIED').replace('JOB_STATE_', '').toLowerCase();
export const ended = (s) => ['completed', 'failed', 'cancelled'].includes(stateName(s));

// Elements without innerHTML: text stays text.
export function el(tag, attrs = {}, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (v === undefined || v === null || v === false) continue;
    if (k === 'class') e.className = v;
    else if (k.startsWith('on')) e.addEventListener(k.slice(2), v);
    else if (k === 'text') e.textContent = v;
    else e.setAttribute(k, v === true ? '' : v);
  }
  for (const c of children.flat()) if (c !== null && c !== undefined && c !== false) e.append(c instanceof Node ? c : String(c));
  return e;
}

export function progressBar(fraction) {
  const bar = el('span', { class: 'bar-fill' });
  bar.style.width = `${Math.max(0, Math.min(1, num(fraction))) * 100}%`;
  return el('span', { class: 'bar', title: `${(num(fraction) * 100).toFixed(1)} %` }, bar);
}

// Regime colours: the same as sphctl regime-map's SVG (caselib/src/regime_map.cpp).
export const REGIME_COLOURS = {
  stratified_smooth: '#1f77b4', stratified_wavy: '#17becf', dispersed: '#d62728',
  dual_continuous: '#9467bd', slug: '#ff7f0e', annular: '#2ca02c',
};
export const regimeColour = (r) => REGIME_COLOURS[r] || '#7f7f7f';
export const regimeName = (r) => (r ? r.replace(/_/g, ' ') : 'no label');
