// Sweeps and studies. A sweep over two fields is drawn as a flow-pattern map that fills in as
// points finish (a colour per regime, each point linking to its job); a study (a sweep with a
// study error) as error against wall time and against the varied spacing, log-log.
import { api } from '../api.js';
import { el, ended, num, regimeColour, regimeName, si, stateName } from '../format.js';
import { logSlope, plotFrame, svg } from '../svgplot.js';
import { jobTable } from './jobs.js';

export async function sweepsPage(root, signal) {
  const box = el('div');
  root.append(el('h1', {}, 'Sweeps & studies'), box);
  async function refresh() {
    const jobs = await api.listJobs({ limit: 1000 });
    const bySweep = new Map();
    for (const j of jobs) if (j.sweepId) (bySweep.get(j.sweepId) || bySweep.set(j.sweepId, []).get(j.sweepId)).push(j);
    if (!bySweep.size) return box.replaceChildren(el('p', { class: 'muted' }, 'No sweep yet: sphctl sweep FILE, sphctl study, or POST /api/v1/sweeps.'));
    box.replaceChildren(el('table', { class: 'jobs' },
      el('thead', {}, el('tr', {}, ['sweep', 'label', 'points', 'completed', 'failed or cancelled', 'running', 'queued'].map((h) => el('th', {}, h)))),
      el('tbody', {}, [...bySweep].map(([id, js]) => {
        const n = (s) => js.filter((j) => stateName(j.state) === s).length;
        return el('tr', {}, el('td', {}, el('a', { href: `#/sweeps/${id}` }, id)), el('td', {}, js[0].label || ''), el('td', { class: 'num' }, js.length),
          el('td', { class: 'num' }, n('completed')), el('td', { class: 'num' }, n('failed') + n('cancelled')), el('td', { class: 'num' }, n('running')), el('td', { class: 'num' }, n('queued')));
      }))));
  }
  await refresh();
  const timer = setInterval(() => refresh().catch(() => {}), 3000);
  signal.addEventListener('abort', () => clearInterval(timer));
}

const overrideOf = (j, path) => (j.overrides || []).find((o) => o.path === path)?.value;

// A published map to compare with, as its transition lines in the sweep's two fields:
//   { "name": "Trallero 1995, Fig. 4", "lines": [{ "label": "ST → ST&MI", "points": [[x, y], ...] }] }
export function parseReferenceMap(text) {
  const m = JSON.parse(text);
  if (typeof m !== 'object' || !Array.isArray(m.lines)) throw new Error('a reference map is {"name": ..., "lines": [{"label": ..., "points": [[x, y], ...]}]}');
  m.lines.forEach((l, i) => {
    if (!Array.isArray(l.points) || l.points.length < 2 || !l.points.every((p) => Array.isArray(p) && p.length === 2 && p.every(Number.isFinite)))
      throw new Error(`lines[${i}].points: at least two [x, y] pairs of numbers`);
  });
  return m;
}

// The flow-pattern map: x and y the first two varied fields; `reference` the transition lines
// of a published map, when one is given.
export function regimeMap(sweep, jobs, reference = null) {
  const [ax, ay] = sweep.axes || [];
  const pts = jobs.map((j) => ({ j, x: Number(overrideOf(j, ax.path)), y: Number(overrideOf(j, ay.path)) })).filter((p) => Number.isFinite(p.x) && Number.isFinite(p.y));
  if (!pts.length) return el('p', { class: 'muted' }, 'The varied fields are not numbers: no map.');
  const { g, X, Y, legendX, legendY } = plotFrame({
    xs: pts.map((p) => p.x), ys: pts.map((p) => p.y), xLabel: ax.label || ax.path, yLabel: ay.label || ay.path,
    xLog: true, yLog: true, title: `Flow-pattern map, sweep ${sweep.id}`,
  });
  if (reference) {
    const clip = `clip-${sweep.id}`;
    const [x0, x1] = [X.px(X.lo), X.px(X.hi)], [y0, y1] = [Y.px(Y.hi), Y.px(Y.lo)];
    g.append(svg('clipPath', { id: clip }, svg('rect', { x: x0, y: y0, width: x1 - x0, height: y1 - y0 })));
    for (const line of reference.lines) {
      const ok = line.points.filter(([x, y]) => (!X.log || x > 0) && (!Y.log || y > 0));
      g.append(svg('polyline', { points: ok.map(([x, y]) => `${X.px(x)},${Y.px(y)}`).join(' '), class: 'transition', 'clip-path': `url(#${clip})` },
        svg('title', {}, `${reference.name || 'reference'}: ${line.label || ''}`)));
    }
  }
  const shown = new Map();
  for (const { j, x, y } of pts) {
    const state = stateName(j.state), regime = j.result?.regime || '';
    const done = state === 'completed' && regime;
    const key = done ? regime : state === 'completed' ? 'no label' : ended(j.state) ? state : 'pending';
    const colour = done ? regimeColour(regime) : ended(j.state) ? '#7f7f7f' : '#bbbbbb';
    shown.set(key, colour);
    g.append(svg('a', { href: `#/jobs/${j.id}` },
      svg('circle', { cx: X.px(x), cy: Y.px(y), r: 8, fill: done ? colour : 'none', stroke: colour, 'stroke-width': 2.5,
        'stroke-dasharray': ended(j.state) ? null : '3 2', class: 'point', 'data-regime': key, 'data-job': j.id },
      svg('title', {}, `${j.id}: ${ax.label || ax.path} = ${x}, ${ay.label || ay.path} = ${y}; ${done ? regimeName(regime) : key}${j.result?.regimeReason ? ` (${j.result.regimeReason})` : ''}`))));
  }
  let ly = legendY;
  for (const [key, colour] of shown) {
    const solid = !['pending', 'failed', 'cancelled', 'no label'].includes(key);
    g.append(svg('circle', { cx: legendX, cy: ly, r: 6, fill: solid ? colour : 'none', stroke: colour, 'stroke-width': 2 }),
      svg('text', { x: legendX + 12, y: ly + 4 }, solid ? regimeName(key) : key));
    ly += 20;
  }
  if (reference) {
    g.append(svg('line', { x1: legendX - 6, x2: legendX + 8, y1: ly, y2: ly, class: 'transition' }), svg('text', { x: legendX + 12, y: ly + 4 }, reference.name || 'reference map'));
    ly += 20;
  }
  g.append(svg('text', { x: legendX - 4, y: ly + 16, class: 'note' }, 'filled: the regime the run ended in'));
  return g;
}

// A study: error against wall time (the cost of accuracy) and against the varied field, both
// log-log, with the observed order and reference slopes 1 and 2.
export function studyPlots(sweep, jobs) {
  const ax = (sweep.axes || [])[0] || { path: '?', label: '?' };
  const pts = jobs.filter((j) => stateName(j.state) === 'completed')
    .map((j) => ({ j, h: Number(overrideOf(j, ax.path)), e: num(j.result?.errors?.[sweep.studyError]), w: num(j.result?.wallS) }))
    .filter((p) => p.h > 0 && p.e > 0 && p.w > 0);
  if (pts.length < 1) {
    const done = jobs.filter((j) => stateName(j.state) === 'completed');
    if (!done.length) return el('p', { class: 'muted' }, 'No point has completed yet.');
    const names = Object.keys(done[0].result?.errors || {}).sort().join(', ') || 'none';
    return el('p', { class: 'error', 'data-testid': 'observed-order' },
      `No completed point reports ${sweep.studyError} above zero; the errors its runs report: ${names}.`);
  }
  const out = el('div', { class: 'study' });
  const order = sweep.observedOrder ? num(sweep.observedOrder) : pts.length >= 2 ? logSlope(pts.map((p) => p.h), pts.map((p) => p.e)) : NaN;
  out.append(el('p', { 'data-testid': 'observed-order' }, `Observed order of ${sweep.studyError}: ${Number.isFinite(order) ? order.toFixed(2) : '– (needs two points)'}`));
  const a = plotFrame({ xs: pts.map((p) => p.w), ys: pts.map((p) => p.e), xLabel: 'wall time (s)', yLabel: `${sweep.studyError}`, xLog: true, yLog: true, title: 'Error against wall time' });
  const b = plotFrame({ xs: pts.map((p) => p.h), ys: pts.map((p) => p.e), xLabel: ax.label || ax.path, yLabel: `${sweep.studyError}`, xLog: true, yLog: true, title: 'Error against spacing' });
  for (const p of pts) {
    a.g.append(svg('a', { href: `#/jobs/${p.j.id}` }, svg('circle', { cx: a.X.px(p.w), cy: a.Y.px(p.e), r: 6, class: 'study-point' }, svg('title', {}, `${p.j.id}: ${si(p.w, 's')}, ${si(p.e)}`))));
    b.g.append(svg('a', { href: `#/jobs/${p.j.id}` }, svg('circle', { cx: b.X.px(p.h), cy: b.Y.px(p.e), r: 6, class: 'study-point' }, svg('title', {}, `${p.j.id}: ${p.h}, ${si(p.e)}`))));
  }
  if (pts.length >= 2) {
    const wSlope = logSlope(pts.map((p) => p.w), pts.map((p) => p.e));
    a.g.append(svg('text', { x: a.legendX, y: a.legendY + 4 }, `slope ${wSlope.toFixed(2)}`));
  }
  // Reference slopes through the finest point, across the plotted range.
  const finest = pts.reduce((m, p) => (p.h < m.h ? p : m));
  let ly = b.legendY;
  const clip = `clip-study-${sweep.id}`;
  b.g.append(svg('clipPath', { id: clip }, svg('rect', { x: b.X.px(b.X.lo), y: b.Y.px(b.Y.hi), width: b.X.px(b.X.hi) - b.X.px(b.X.lo), height: b.Y.px(b.Y.lo) - b.Y.px(b.Y.hi) })));
  for (const [slope, cls] of [[1, 'ref1'], [2, 'ref2']]) {
    const e = (h) => finest.e * (h / finest.h) ** slope;
    const h0 = b.X.lo, h1 = b.X.hi;
    b.g.append(svg('line', { x1: b.X.px(h0), y1: b.Y.px(e(h0)), x2: b.X.px(h1), y2: b.Y.px(e(h1)), class: `ref ${cls}`, 'clip-path': `url(#${clip})` }));
    b.g.append(svg('line', { x1: b.legendX - 6, x2: b.legendX + 10, y1: ly, y2: ly, class: `ref ${cls}` }), svg('text', { x: b.legendX + 14, y: ly + 4 }, `slope ${slope}`));
    ly += 20;
  }
  b.g.append(svg('text', { x: b.legendX, y: ly + 4 }, `observed ${Number.isFinite(order) ? order.toFixed(2) : '–'}`));
  out.append(a.g, b.g);
  return out;
}

export async function sweepPage(root, signal, id) {
  const head = el('p', { 'data-testid': 'sweep-head' });
  const figure = el('div', { class: 'figure', 'data-testid': 'sweep-figure' });
  const table = el('div');
  const refKey = `sphd.reference-map.${id}`;
  const refInput = el('input', { type: 'file', accept: '.json', 'aria-label': 'reference map' });
  const refNote = el('span', { class: 'muted' });
  const compare = el('p', {}, 'Compare with a published map: ', refInput, ' ', refNote);
  root.append(el('h1', {}, `Sweep ${id}`), head, figure, compare, el('h2', {}, 'Points'), table);
  let timer = null;
  let reference = null;
  const buttons = new Map();
  try {
    reference = sessionStorage.getItem(refKey) ? parseReferenceMap(sessionStorage.getItem(refKey)) : null;
  } catch {
    sessionStorage.removeItem(refKey);
  }
  refInput.addEventListener('change', async () => {
    try {
      const text = await refInput.files[0].text();
      reference = parseReferenceMap(text);
      sessionStorage.setItem(refKey, text);
      refNote.textContent = `${reference.name || 'reference'}: ${reference.lines.length} transition line(s)`;
      await refresh();
    } catch (e) {
      refNote.textContent = `not a reference map: ${e.message}`;
    }
  });
  async function refresh() {
    const [sweep, jobs] = await Promise.all([api.getSweep(id), api.listJobs({ sweepId: id, limit: 1000 })]);
    const total = num(sweep.total), done = num(sweep.completed), failed = num(sweep.failed);
    head.textContent = `${sweep.studyError ? `Study of ${sweep.studyError}` : 'Sweep'}: ${done} of ${total} completed, ${failed} failed or cancelled; varies ${(sweep.axes || []).map((a) => a.label || a.path).join(', ') || '–'}`;
    if (sweep.studyError) figure.replaceChildren(studyPlots(sweep, jobs));
    else if ((sweep.axes || []).length >= 2) figure.replaceChildren(regimeMap(sweep, jobs, reference));
    else figure.replaceChildren(el('p', { class: 'muted' }, 'A sweep of one field: its points are listed below.'));
    compare.hidden = Boolean(sweep.studyError) || (sweep.axes || []).length < 2;
    table.replaceChildren(jobTable(jobs, refresh, buttons));
    if (done + failed >= total && timer) clearInterval(timer), (timer = null);
  }
  await refresh();
  timer = setInterval(() => refresh().catch(() => {}), 3000);
  signal.addEventListener('abort', () => timer && clearInterval(timer));
}
