// The dashboard: a client of sphd's HTTP API (/api/v1/), one page per hash route.
//   #/jobs  #/jobs/ID  #/submit  #/sweeps  #/sweeps/ID (a regime map, or a study's plots)
import 'uplot/dist/uPlot.min.css';
import './style.css';
import { dashboardConfig, onUnauthorized, setToken, token } from './api.js';
import { el } from './format.js';
import { jobsPage } from './pages/jobs.js';
import { jobPage } from './pages/job.js';
import { submitPage } from './pages/submit.js';
import { sweepsPage, sweepPage } from './pages/sweeps.js';

const routes = [
  [/^#\/jobs\/([A-Za-z0-9]+)$/, jobPage, 'jobs'],
  [/^#\/jobs$/, jobsPage, 'jobs'],
  [/^#\/submit$/, submitPage, 'submit'],
  [/^#\/sweeps\/([A-Za-z0-9]+)$/, sweepPage, 'sweeps'],
  [/^#\/sweeps$/, sweepsPage, 'sweeps'],
];

let current = null;  // the open page's AbortController

function show() {
  if (current) current.abort();
  current = new AbortController();
  const hash = location.hash || '#/jobs';
  const root = document.getElementById('page');
  root.replaceChildren();
  for (const [re, page, nav] of routes) {
    const m = hash.match(re);
    if (!m) continue;
    for (const a of document.querySelectorAll('[data-nav]')) a.classList.toggle('active', a.dataset.nav === nav);
    page(root, current.signal, ...m.slice(1)).catch((e) => {
      if (!current.signal.aborted) root.append(el('p', { class: 'error', role: 'alert' }, String(e.message || e)));
    });
    return;
  }
  root.append(el('p', { class: 'error' }, `No page ${hash}: see Jobs.`));
}

function askToken() {
  const d = document.getElementById('token-dialog');
  if (d.open) return;
  document.getElementById('token-input').value = token();
  d.showModal();
}

document.getElementById('token-button').addEventListener('click', askToken);
document.getElementById('token-cancel').addEventListener('click', () => document.getElementById('token-dialog').close());
document.getElementById('token-form').addEventListener('submit', () => {
  setToken(document.getElementById('token-input').value.trim());
  document.getElementById('connection').textContent = '';
  show();
});
onUnauthorized(() => {
  document.getElementById('connection').textContent = 'no valid token';
  askToken();
});
window.addEventListener('hashchange', show);
// A daemon with tokens: ask first, so that no call goes out bound to be refused.
dashboardConfig().then((c) => {
  if (c.tokenRequired && !token()) {
    document.getElementById('connection').textContent = 'this daemon asks for a token';
    askToken();
  } else show();
});
