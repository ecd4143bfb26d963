// Every job: state, progress, ETA, device, particles, speed; filter by state and sweep; cancel.
// Refreshed every 2 s.
import { api } from '../api.js';
import { count, duration, el, ended, num, progressBar, si, stateName, when } from '../format.js';

const STATES = ['', 'QUEUED', 'RUNNING', 'COMPLETED', 'FAILED', 'CANCELLED'];

// `buttons`: each job's Cancel button, kept across refreshes (the rows are rebuilt every 2 s; a
// click whose press and release met two different buttons would be lost).
export function jobRow(j, refresh, buttons = new Map()) {
  const live = j.live || {}, result = j.result || {};
  const running = stateName(j.state) === 'running';
  const particles = result.particles || live.particles;
  const speed = running ? live.particleStepsPerS : result.particleStepsPerS;
  if (!ended(j.state) && !buttons.has(j.id))
    buttons.set(j.id, el('button', {
        type: 'button', class: 'small', 'data-testid': `cancel-${j.id}`,
        onclick: async (e) => {
          const button = e.currentTarget;
          button.disabled = true;
          try {
            await api.cancelJob(j.id);
          } catch (err) {
            button.disabled = false;
            alert(err.message);
          }
          refresh();
        },
      }, 'Cancel'));
  const cancel = ended(j.state) ? '' : buttons.get(j.id);
  return el('tr', { 'data-job': j.id },
    el('td', {}, el('a', { href: `#/jobs/${j.id}` }, j.id)),
    el('td', {}, j.name || ''),
    el('td', {}, j.label || ''),
    el('td', {}, el('span', { class: `state ${stateName(j.state)}` }, stateName(j.state))),
    el('td', { class: 'progress' }, progressBar(j.progress), ` ${(num(j.progress) * 100).toFixed(0)} %`),
    el('td', {}, running ? duration(live.etaS) : ended(j.state) ? duration(result.wallS) : '–'),
    el('td', {}, j.device || result.device || '–'),
    el('td', { class: 'num' }, particles ? count(particles) : '–'),
    el('td', { class: 'num' }, speed ? si(speed, 'p·steps/s') : '–'),
    el('td', {}, j.sweepId ? el('a', { href: `#/sweeps/${j.sweepId}` }, j.sweepId) : ''),
    el('td', {}, when(j.submitTime)),
    el('td', {}, cancel));
}

export function jobTable(jobs, refresh, buttons = new Map()) {
  return el('table', { class: 'jobs', 'data-testid': 'jobs-table' },
    el('thead', {}, el('tr', {}, ...['job', 'case', 'label', 'state', 'progress', 'ETA / wall', 'device', 'particles', 'speed', 'sweep', 'submitted', ''].map((h) => el('th', {}, h)))),
    el('tbody', {}, jobs.map((j) => jobRow(j, refresh, buttons))));
}

export async function jobsPage(root, signal) {
  const params = new URLSearchParams(location.search);
  const state = el('select', { 'aria-label': 'state' }, STATES.map((s) => el('option', { value: s }, s ? s.toLowerCase() : 'every state')));
  const sweep = el('input', { placeholder: 'sweep id', size: 14, 'aria-label': 'sweep', value: params.get('sweep') || '' });
  const table = el('div');
  const note = el('p', { class: 'muted' });
  const buttons = new Map();
  root.append(el('h1', {}, 'Jobs'), el('div', { class: 'filters' }, 'State ', state, ' Sweep ', sweep), table, note);
  async function refresh() {
    try {
      const jobs = await api.listJobs({ states: state.value ? [`JOB_STATE_${state.value}`] : [], sweepId: sweep.value.trim(), limit: 500 });
      table.replaceChildren(jobs.length ? jobTable(jobs, refresh, buttons) : el('p', { class: 'muted' }, 'No jobs yet: submit one.'));
      note.textContent = `${jobs.length} job(s), refreshed ${new Date().toLocaleTimeString()}`;
    } catch (e) {
      table.replaceChildren(el('p', { class: 'error', role: 'alert' }, e.message));
    }
  }
  state.addEventListener('change', refresh);
  sweep.addEventListener('change', refresh);
  await refresh();
  const timer = setInterval(refresh, 2000);
  signal.addEventListener('abort', () => clearInterval(timer));
}
