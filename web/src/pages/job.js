// One job: its state and speed, the live particle view with a time slider over the frames
// stored so far, live curves of Δt, density error and kinetic energy, the governing Δt limit,
// the summary, the log tail and the result files.
import { ApiError, api, download, liveFrame, storedFrame, watchJob } from '../api.js';
import { count, duration, el, ended, num, progressBar, regimeColour, regimeName, si, stateName } from '../format.js';
import { Curve } from '../plots.js';
import { ParticleView, QUANTITIES } from '../particles.js';

const MAX_PARTICLES = 400000;  // the Y-junction's ~270,000 drawn whole
const KEEP_FRAMES = 40;        // frames of a running job kept for the slider

function summaryTable(r) {
  const rows = [
    ['status', r.status],
    ['device', r.device],
    ['particles', count(r.particles)],
    ['steps', count(r.steps)],
    ['end time', si(r.tEnd, 's', 4)],
    ['wall time', duration(r.wallS)],
    ['speed', si(r.particleStepsPerS, 'particle-steps/s')],
    ['max density error |ρ/ρ0 − 1|', si(r.maxDensityError, '', 3)],
    ['governing Δt limit', r.governingDtLimit || '–'],
  ];
  for (const [k, v] of Object.entries(r.errors || {}).sort()) rows.push([`error: ${k}`, si(v, '', 4)]);
  if (r.regime) rows.push(['flow regime', el('span', { class: 'regime' }, el('span', { class: 'swatch', 'data-colour': regimeColour(r.regime) }), `${regimeName(r.regime)} (${r.regimeReason || ''})`)]);
  if (r.failure && r.failure.limit) rows.push(['stopped by', `${r.failure.limit}: ${r.failure.message} (t = ${si(r.failure.time, 's')}, step ${r.failure.step})`]);
  const t = el('table', { class: 'summary', 'data-testid': 'summary' }, rows.map(([k, v]) => el('tr', {}, el('th', {}, k), el('td', {}, v ?? '–'))));
  for (const s of t.querySelectorAll('.swatch')) s.style.background = s.dataset.colour;
  return t;
}

// The admitted case: its parameters (each with the value it ran with), then the whole case with
// every number worked out, as sphd stores it.
function caseView(spec) {
  const out = [];
  const params = Object.entries(spec.parameters || {}).sort(([a], [b]) => a.localeCompare(b));
  const expressions = spec.expressions || {};
  if (params.length) {
    out.push(el('table', { class: 'summary', 'data-testid': 'parameters' },
      el('tr', {}, el('th', {}, 'parameter'), el('th', {}, 'value'), el('th', {}, 'written as')),
      params.map(([name, p]) => el('tr', {}, el('th', {}, p.unit ? `${name} (${p.unit})` : name),
        el('td', {}, String(p.value ?? 0)), el('td', {}, expressions[`parameters.${name}.value`] || '')))));
  }
  out.push(el('details', {}, el('summary', {}, 'the resolved case (JSON)'),
    el('pre', { class: 'log', 'data-testid': 'resolved-case' }, JSON.stringify(spec, null, 2))));
  return out;
}

export async function jobPage(root, signal, id) {
  let job = await api.getJob(id);
  const head = el('div', { class: 'job-head', 'data-testid': 'job-head' });
  const viewBox = el('div', { class: 'view' });
  const quantity = el('select', { 'aria-label': 'colour by', 'data-testid': 'quantity' },
    Object.entries(QUANTITIES).map(([k, q]) => el('option', { value: k }, q.unit ? `${q.label} (${q.unit})` : q.label)));
  const walls = el('input', { type: 'checkbox', checked: true, 'aria-label': 'walls' });
  const slider = el('input', { type: 'range', min: 0, max: 0, value: 0, 'aria-label': 'frame', 'data-testid': 'slider', disabled: true });
  const sliderLabel = el('span', { class: 'muted' }, 'no frame yet');
  const fit = el('button', { type: 'button', class: 'small' }, 'Fit');
  const dtLimit = el('p', { 'data-testid': 'dt-limit' });
  const plots = el('div', { class: 'plots' });
  const summary = el('div');
  const logBox = el('pre', { class: 'log', 'data-testid': 'log' });
  const files = el('div', { class: 'files' });
  const caseBox = el('div', { 'data-testid': 'case' });
  root.append(
    el('h1', {}, `Job ${id}`), head,
    el('section', {}, el('h2', {}, 'Particles'),
      el('div', { class: 'controls' }, 'Colour by ', quantity, el('label', {}, walls, ' walls'), fit, ' ', slider, ' ', sliderLabel),
      viewBox),
    el('section', {}, el('h2', {}, 'Run'), dtLimit, plots),
    el('section', {}, el('h2', {}, 'Summary'), summary),
    el('section', {}, el('h2', {}, 'Case'), caseBox),
    el('section', {}, el('h2', {}, 'Result files'), files),
    el('section', {}, el('h2', {}, 'Log'), logBox));
  api.getJobCase(id).then((spec) => caseBox.append(...caseView(spec))).catch(() => caseBox.append('–'));
  const view = new ParticleView(viewBox, job.phaseNames || []);
  quantity.addEventListener('change', () => view.setQuantity(quantity.value));
  walls.addEventListener('change', () => view.setWalls(walls.checked));
  fit.addEventListener('click', () => view.fit());

  const curves = {
    dt: new Curve(plots, 'Δt', 's', { log: true }),
    rho: new Curve(plots, 'max density error |ρ/ρ0 − 1|', '', { log: true }),
    ke: new Curve(plots, 'kinetic energy', 'J'),
  };
  let last = {};
  // One button for the page's life: the line beside it is redrawn with every event, the button
  // is not, so a click never lands on one that has just been replaced.
  const cancel = el('button', { type: 'button', 'data-testid': 'cancel-job', onclick: async () => {
    cancel.disabled = true;
    try {
      job = await api.cancelJob(id);
      renderHead();
    } catch (e) {
      alert(e.message);
    }
  } }, 'Cancel');
  const info = el('span', { class: 'job-info' });
  head.append(info, cancel);
  function renderHead() {
    const live = job.live || {}, r = job.result || {};
    const running = stateName(job.state) === 'running';
    cancel.hidden = ended(job.state);
    info.replaceChildren(
      el('span', { class: `state ${stateName(job.state)}`, 'data-testid': 'state' }, stateName(job.state)),
      el('strong', {}, job.name || ''), job.label ? el('span', { class: 'muted' }, job.label) : '',
      progressBar(job.progress), el('span', { 'data-testid': 'progress' }, `${(num(job.progress) * 100).toFixed(1)} %`),
      el('span', {}, `t = ${si(last.time ?? r.tEnd, 's', 4)} of ${si(last.endTime, 's', 4)}`),
      el('span', {}, running ? `ETA ${duration(last.etaS)}` : ended(job.state) ? `wall ${duration(r.wallS)}` : ''),
      el('span', {}, job.device || r.device || ''),
      job.clusterJob ? el('span', { class: 'muted', 'data-testid': 'cluster-job' },
        `Slurm job ${job.clusterJob}${job.requeues ? `, sent again ${job.requeues}×` : ''}`) : '',
      el('span', {}, (r.particles || last.particles) ? `${count(r.particles || last.particles)} particles` : ''),
      el('span', {}, (running ? last.particleStepsPerS : r.particleStepsPerS) ? si(running ? last.particleStepsPerS : r.particleStepsPerS, 'particle-steps/s') : ''),
      job.sweepId ? el('a', { href: `#/sweeps/${job.sweepId}` }, `sweep ${job.sweepId}`) : '');
  }
  function renderEnd() {
    summary.replaceChildren(job.result ? summaryTable(job.result) : el('p', { class: 'muted' }, 'Once the job has ended.'));
    files.replaceChildren(...(job.files || []).map((f) =>
      el('button', { type: 'button', class: 'small', 'data-file': f, onclick: () => download(id, f).catch((e) => alert(e.message)) }, `⤓ ${f}`)));
    if (!(job.files || []).length) files.append(el('p', { class: 'muted' }, ended(job.state) ? 'none' : 'frames.h5, frames.xdmf and summary.json, once the job has ended'));
  }
  renderHead();
  renderEnd();

  // Frames: those of a running job as they come (kept for the slider), then the stored ones.
  let seen = [], stored = null;
  // When each frame's marker came (the daemon wrote the frame then) and when the page drew it:
  // what bench/dashboard_latency.mjs reads as the frame's latency.
  const markers = new Map();
  window.sphdFrameTimings = [];
  function showSlider() {
    const n = stored ? stored.length : seen.length;
    slider.max = Math.max(0, n - 1);
    slider.disabled = n < 2;
  }
  async function showFrame(k) {
    if (stored) {
      const f = await storedFrame(id, k, MAX_PARTICLES, signal);
      view.setFrame(f);
      sliderLabel.textContent = `frame ${k + 1} of ${stored.length}, t = ${si(stored[k], 's', 4)} (stored)`;
    } else if (seen[k]) {
      view.setFrame(seen[k]);
      sliderLabel.textContent = `frame ${k + 1} of ${seen.length} seen, t = ${si(seen[k].time, 's', 4)}${k === seen.length - 1 ? ' (live)' : ''}`;
    }
  }
  slider.addEventListener('input', () => showFrame(Number(slider.value)).catch(() => {}));
  async function loadStored() {
    try {
      stored = await api.storedFrames(id);
    } catch (e) {
      if (!(e instanceof ApiError)) throw e;
      sliderLabel.textContent = e.message;
      return;
    }
    showSlider();
    if (stored.length) {
      slider.value = stored.length - 1;
      await showFrame(stored.length - 1);
    }
  }
  async function liveFrames() {
    let after = 0;
    while (!signal.aborted && !ended(job.state)) {
      let f, state;
      try {
        ({ frame: f, state } = await liveFrame(id, after, MAX_PARTICLES, signal));
      } catch (e) {
        if (signal.aborted) return;
        await new Promise((ok) => setTimeout(ok, 2000));
        continue;
      }
      if (ended(state)) break;  // its frames are stored now
      if (!f) {
        if (state !== 'JOB_STATE_RUNNING') await new Promise((ok) => setTimeout(ok, 1000));  // queued
        continue;
      }
      after = f.sequence;
      seen.push(f);
      if (seen.length > KEEP_FRAMES) seen = seen.filter((_, i) => i % 2 === 1 || i === seen.length - 1);
      const atEnd = Number(slider.value) >= seen.length - 2;
      showSlider();
      if (atEnd) {
        slider.value = seen.length - 1;
        await showFrame(seen.length - 1);
        if (markers.has(f.sequence))
          window.sphdFrameTimings.push({ sequence: f.sequence, particles: f.n, ms: performance.now() - markers.get(f.sequence) });
      }
    }
  }
  if (ended(job.state)) loadStored();
  else liveFrames().then(() => !signal.aborted && loadStored());

  const logLines = [];
  watchJob(id, (e) => {
    if (e.status) {
      job = e.status;
      renderHead();
    } else if (e.progress) {
      const p = e.progress;
      last = Object.fromEntries(Object.entries(p).map(([k, v]) => [k, k === 'dtLimit' ? v : num(v)]));
      const t = num(p.time);
      curves.dt.add(t, num(p.dt));
      curves.rho.add(t, num(p.maxDensityError));
      curves.ke.add(t, num(p.kineticEnergy));
      dtLimit.textContent = `governing Δt limit: ${p.dtLimit || '–'} (Δt = ${si(p.dt, 's')})`;
      if (p.endTime) job.progress = Math.min(1, t / num(p.endTime));
      renderHead();
    } else if (e.frame) {
      markers.set(Number(e.sequence), performance.now());
    } else if (e.log) {
      logLines.push(`[${e.log.level}] ${e.log.text}`);
      if (logLines.length > 200) logLines.shift();
      logBox.textContent = logLines.join('\n');
      logBox.scrollTop = logBox.scrollHeight;
    } else if (e.finished) {
      job = e.finished;
      renderHead();
      renderEnd();
      if (!job.result?.governingDtLimit) return;
      dtLimit.textContent = `governing Δt limit over the run: ${job.result.governingDtLimit}`;
    }
  }, signal).catch((e) => {
    if (!signal.aborted) logBox.textContent += `\n(watch stopped: ${e.message})`;
  });
}
