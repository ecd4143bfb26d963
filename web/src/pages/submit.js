// Submit a case: a shipped one, pasted or uploaded YAML/JSON, with overrides; "Check" asks the
// daemon to validate without queueing (every bad field with its line, value and reason), then
// "Submit" queues it and opens the new job.
import shipped from 'shipped-cases';
import { ApiError, api } from '../api.js';
import { el } from '../format.js';

// "path = value" per line; blank lines and # comments skipped.
export function parseOverrides(text) {
  const out = [], bad = [];
  text.split('\n').forEach((line, i) => {
    const s = line.replace(/#.*$/, '').trim();
    if (!s) return;
    const eq = s.indexOf('=');
    if (eq <= 0) bad.push(`override line ${i + 1}: '${s}' is not path = value`);
    else out.push({ path: s.slice(0, eq).trim(), value: s.slice(eq + 1).trim() });
  });
  return { overrides: out, bad };
}

function errorList(e) {
  const lines = e.message.split('\n').map((s) => s.trim()).filter(Boolean);
  return el('div', { class: 'error', role: 'alert', 'data-testid': 'errors' },
    el('strong', {}, `${e.code || 'refused'} (HTTP ${e.status})`),
    el('ul', {}, lines.map((l) => el('li', {}, l))));
}

export async function submitPage(root) {
  const names = Object.keys(shipped);
  const pick = el('select', { 'aria-label': 'shipped case', 'data-testid': 'shipped' },
    el('option', { value: '' }, '— a shipped case —'), names.map((n) => el('option', { value: n }, n)));
  const upload = el('input', { type: 'file', accept: '.yaml,.yml,.json', 'aria-label': 'upload a case file' });
  const text = el('textarea', { rows: 22, cols: 90, spellcheck: 'false', 'aria-label': 'case (YAML or JSON)', 'data-testid': 'case-text' });
  const overrides = el('textarea', { rows: 4, cols: 90, spellcheck: 'false', placeholder: 'time.end_time = 0.05\nparticle_spacing = 0.01', 'aria-label': 'overrides', 'data-testid': 'overrides' });
  const device = el('select', { 'aria-label': 'device' }, ['DEVICE_AUTO', 'DEVICE_CPU', 'DEVICE_CUDA'].map((d) => el('option', { value: d }, d.replace('DEVICE_', '').toLowerCase())));
  const priority = el('input', { type: 'number', value: 0, step: 1, 'aria-label': 'priority' });
  const label = el('input', { size: 30, 'aria-label': 'label' });
  const result = el('div', { 'data-testid': 'submit-result' });
  const check = el('button', { type: 'button', 'data-testid': 'check' }, 'Check');
  const submit = el('button', { type: 'button', class: 'primary', 'data-testid': 'submit' }, 'Submit');
  root.append(
    el('h1', {}, 'Submit a case'),
    el('div', { class: 'form' },
      el('label', {}, 'Start from ', pick, ' or upload ', upload),
      el('label', { class: 'block' }, 'Case (YAML or JSON, as sphctl run reads it)', text),
      el('label', { class: 'block' }, 'Overrides (one "path = value" a line, as sphctl run --set)', overrides),
      el('div', {}, el('label', {}, 'Device ', device), el('label', {}, ' Priority ', priority), el('label', {}, ' Label ', label)),
      el('div', { class: 'buttons' }, check, submit)),
    result);
  pick.addEventListener('change', () => {
    if (pick.value) text.value = shipped[pick.value];
  });
  upload.addEventListener('change', async () => {
    if (upload.files[0]) text.value = await upload.files[0].text();
  });
  async function send(validateOnly) {
    const o = parseOverrides(overrides.value);
    if (o.bad.length) return result.replaceChildren(el('div', { class: 'error', role: 'alert', 'data-testid': 'errors' }, el('ul', {}, o.bad.map((b) => el('li', {}, b)))));
    if (!text.value.trim()) return result.replaceChildren(el('p', { class: 'error', role: 'alert', 'data-testid': 'errors' }, 'The case is empty: pick, paste or upload one.'));
    const request = { caseText: text.value, overrides: o.overrides, device: device.value, priority: Number(priority.value) || 0, label: label.value, validateOnly };
    check.disabled = submit.disabled = true;
    try {
      const r = await api.submitCase(request);
      if (validateOnly) result.replaceChildren(el('p', { class: 'ok', 'data-testid': 'valid' }, `The case ${r.job?.name || ''} is valid: nothing is queued yet.`));
      else location.hash = `#/jobs/${r.job.id}`;
    } catch (e) {
      if (!(e instanceof ApiError)) throw e;
      result.replaceChildren(errorList(e));
    } finally {
      check.disabled = submit.disabled = false;
    }
  }
  check.addEventListener('click', () => send(true));
  submit.addEventListener('click', () => send(false));
}
