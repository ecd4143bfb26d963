// The dashboard in headless Chromium (Debian's, driven by playwright-core) against a real sphd
// on 127.0.0.1 with a token, started here: a page without the token gets no data; with it, the
// demo case is checked (a bad override refused per field) and submitted through the page, its
// progress rises, the particle canvas draws, the job completes and its summary appears; the
// jobs page filters by state and cancels a running job; a
// two-point sweep's map shows two coloured points; a running two-phase job (Rayleigh–Taylor) is
// drawn by phase and cancelled from its page. No page may log a console error. Screenshots go to SPH_BROWSER_OUT.
//   SPHD=build/server/sphd SPH_CASES_DIR=cases SPH_BROWSER_OUT=DIR node --test tests/browser/dashboard.test.mjs
import assert from 'node:assert/strict';
import { spawn } from 'node:child_process';
import { randomBytes } from 'node:crypto';
import { existsSync, mkdirSync, mkdtempSync, openSync, readFileSync, writeFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { after, before, test } from 'node:test';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const require = createRequire(path.join(here, '../../web/package.json'));
let chromium;
try {
  ({ chromium } = require('playwright-core'));
} catch {
  throw new Error('playwright-core is not installed: run deploy/install-deps (npm ci in web/)');
}

const SPHD = process.env.SPHD;
const CASES = process.env.SPH_CASES_DIR || path.join(here, '../../cases');
const OUT = process.env.SPH_BROWSER_OUT || mkdtempSync(path.join(tmpdir(), 'sph-browser-'));
const CHROMIUM = process.env.CHROMIUM || '/usr/bin/chromium';
const TOKEN = `dash-${randomBytes(12).toString('hex')}`;
mkdirSync(OUT, { recursive: true });

let daemon, base, browser;

const sleep = (ms) => new Promise((ok) => setTimeout(ok, ms));
async function waitFor(what, f, timeoutMs) {
  const end = Date.now() + timeoutMs;
  for (;;) {
    const v = await f();
    if (v) return v;
    if (Date.now() > end) throw new Error(`timed out after ${timeoutMs / 1000} s waiting for ${what}`);
    await sleep(200);
  }
}

before(async () => {
  assert.ok(SPHD && existsSync(SPHD), 'SPHD names the sphd binary');
  assert.ok(existsSync(CHROMIUM), `no Chromium at ${CHROMIUM}: run deploy/install-deps (Debian's chromium), or set CHROMIUM`);
  const work = mkdtempSync(path.join(tmpdir(), 'sph-dashboard-'));
  const tokens = path.join(work, 'tokens');
  writeFileSync(tokens, `${TOKEN} alice admin\n`, { mode: 0o600 });
  const log = openSync(path.join(OUT, 'sphd.log'), 'w');
  daemon = spawn(SPHD, ['--listen', '127.0.0.1:0', '--port-file', path.join(work, 'port'), '--http-listen', '127.0.0.1:0',
    '--http-port-file', path.join(work, 'http_port'), '--data-dir', path.join(work, 'data'), '--token-file', tokens,
    '--cpu-threads', '1', '--progress-interval', '0.1'], { stdio: ['ignore', log, log] });
  const port = await waitFor('sphd to write its port files', () => existsSync(path.join(work, 'port')) && readFileSync(path.join(work, 'http_port'), 'utf8').trim(), 30000);
  base = `http://127.0.0.1:${port}`;
  browser = await chromium.launch({
    executablePath: CHROMIUM,
    args: ['--no-sandbox', '--disable-quic', '--no-first-run', '--disable-background-networking', '--disable-component-update',
      '--disable-sync', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
  });
});

after(async () => {
  if (browser) await browser.close();
  if (daemon) {
    daemon.kill('SIGTERM');
    await new Promise((ok) => daemon.once('exit', ok));
  }
});

// A 1280×800 page that records every console error and uncaught exception.
async function openPage() {
  const context = await browser.newContext({ viewport: { width: 1280, height: 800 } });
  const page = await context.newPage();
  page.errors = [];
  page.on('console', (m) => m.type() === 'error' && page.errors.push(m.text()));
  page.on('pageerror', (e) => page.errors.push(String(e)));
  return page;
}

async function enterToken(page) {
  await page.goto(`${base}/#/jobs`);
  await page.waitForSelector('#token-dialog[open]');
  await page.fill('#token-input', TOKEN);
  await page.click('#token-ok');
}

// The API from the test itself (as curl would), for what the page does not start.
async function api(method, route, body) {
  const r = await fetch(`${base}/api/v1/${route}`, {
    method, headers: { Authorization: `Bearer ${TOKEN}`, 'Content-Type': 'application/json' }, body: body && JSON.stringify(body),
  });
  assert.equal(r.status, 200, `${method} ${route}: ${await r.clone().text()}`);
  return r.json();
}

// Pixels of the particle canvas that are not its white background.
const drawnPixels = (page) => page.evaluate(() => {
  const c = document.querySelector('canvas.particles');
  const copy = document.createElement('canvas');
  copy.width = c.width;
  copy.height = c.height;
  const g = copy.getContext('2d');
  g.drawImage(c, 0, 0);
  const d = g.getImageData(0, 0, copy.width, copy.height).data;
  let n = 0;
  for (let i = 0; i < d.length; i += 4) if (d[i + 3] > 0 && (d[i] < 240 || d[i + 1] < 240 || d[i + 2] < 240)) ++n;
  return n;
});

// A small two-phase periodic duct (the seed's, 5 cm long at dp 0.5 mm): seconds per run.
const duct = (endTime) => ({
  name: 'duct_small', dimensions: 2, particle_spacing: 5e-4,
  smoothing: { kernel: 'KERNEL_WENDLAND_C2', coef_h: 1.2 },
  phases: [
    { name: 'water', density: 998, sound_speed: 12, viscosity: { artificial: { alpha: 0.01 } } },
    { name: 'oil', density: 840, sound_speed: 12, viscosity: { artificial: { alpha: 0.045 } } },
  ],
  density_diffusion: { kind: 'DENSITY_DIFFUSION_KIND_FOURTAKAS', delta: 0.1 },
  gravity: { y: -9.81 },
  fluid_blocks: [
    { box: { min: { x: 0, y: 0 }, max: { x: 0.05, y: 0.005 } }, phase: 0, velocity: { x: 0.16 } },
    { box: { min: { x: 0, y: 0.005 }, max: { x: 0.05, y: 0.010 } }, phase: 1, velocity: { x: 0.085 } },
  ],
  containers: [{ inner: { min: { x: 0, y: 0 }, max: { x: 0.05, y: 0.010 } }, walls: ['SIDE_Y_MIN', 'SIDE_Y_MAX'] }],
  domain: { box: { min: { x: 0, y: -0.002 }, max: { x: 0.05, y: 0.012 } }, periodic_x: true },
  time: { end_time: endTime, output_interval: endTime / 10 },
  stability: { max_density_error: 0.05 },
  flow_regime: { duct_bottom: 0, duct_top: 0.010 },
});

test('without the token the page loads but gets no data', async () => {
  const page = await openPage();
  await page.goto(`${base}/#/jobs`);
  await page.waitForSelector('#token-dialog[open]');
  assert.equal(await page.locator('[data-testid=jobs-table]').count(), 0);
  const statuses = await page.evaluate(async (b) => Promise.all(['jobs', 'jobs/j0000000000/events', 'sweeps/s0000000000'].map(
    async (r) => (await fetch(`${b}/api/v1/${r}`)).status)), base);
  assert.deepEqual(statuses, [401, 401, 401]);
  await page.screenshot({ path: path.join(OUT, 'no_token.png') });
  // The page itself made no call: the browser's only complaints are the test's three.
  assert.equal(page.errors.length, 3, page.errors.join('\n'));
  assert.ok(page.errors.every((e) => e.includes('401')), page.errors.join('\n'));
  await page.context().close();
});

test('submit the demo case through the page, watch it draw and complete', async () => {
  const page = await openPage();
  await enterToken(page);
  await page.waitForSelector('text=No jobs yet');
  await page.click('a[data-nav=submit]');
  await page.selectOption('[data-testid=shipped]', 'demo.yaml');
  // A bad override is refused per field before anything is queued.
  await page.fill('[data-testid=overrides]', 'particle_spacing = -1');
  await page.click('[data-testid=check]');
  const errors = await page.locator('[data-testid=errors]').textContent({ timeout: 10000 });
  assert.match(errors, /INVALID_ARGUMENT/);
  assert.match(errors, /particle_spacing/);
  assert.equal((await api('GET', 'jobs')).jobs, undefined, 'nothing was queued');
  await page.fill('[data-testid=overrides]', 'time.end_time = 0.5');
  await page.click('[data-testid=check]');
  await page.waitForSelector('[data-testid=valid]');
  await page.click('[data-testid=submit]');
  await page.waitForURL(/#\/jobs\/j[0-9a-f]+$/);
  // Progress rises while it runs, and the particle view draws its frames.
  await waitFor('progress above 0 %', async () => {
    const p = parseFloat(await page.locator('[data-testid=progress]').textContent());
    return p > 0;
  }, 120000);
  await waitFor('particles drawn on the canvas', async () => (await drawnPixels(page)) > 200, 120000);
  await waitFor('the job to complete', async () => (await page.locator('[data-testid=state]').textContent()) === 'completed', 300000);
  const summary = await page.locator('[data-testid=summary]').textContent({ timeout: 10000 });
  assert.match(summary, /completed/);
  assert.match(summary, /particle-steps\/s/);
  // The case it ran, as sphd admitted it (every number worked out).
  const resolved = await page.locator('[data-testid=resolved-case]').textContent({ timeout: 10000 });
  assert.match(resolved, /"particleSpacing": 0\.02/);
  // The stored frames replace the live ones: the slider spans them and the canvas still draws.
  await waitFor('the slider over the stored frames', async () => (await page.locator('[data-testid=slider]').getAttribute('max')) === '10', 20000);
  await waitFor('the last stored frame drawn', async () => (await drawnPixels(page)) > 200, 20000);
  await page.screenshot({ path: path.join(OUT, 'job_completed.png'), fullPage: true });
  // The one refusal the test asked for (the bad override) is the browser's only complaint.
  assert.deepEqual(page.errors, ['Failed to load resource: the server responded with a status of 400 (Bad Request)']);
  await page.context().close();
});

test('the jobs page filters by state and cancels a running job', async () => {
  const { job } = await api('POST', 'jobs', { spec: duct(5), label: 'cancelled from the jobs page' });
  const page = await openPage();
  await enterToken(page);
  await page.selectOption('select[aria-label=state]', 'RUNNING');
  const row = page.locator(`tr[data-job=${job.id}]`);
  await waitFor('the job listed as running', async () => (await row.count()) === 1 && (await row.locator('.state').textContent()) === 'running', 60000);
  assert.match(await row.textContent(), /p·steps\/s/, 'its speed, with its unit');
  await page.click(`[data-testid=cancel-${job.id}]`);
  // Filtered to running jobs, it leaves the list; all states shown, it is cancelled.
  await waitFor('the job gone from the running ones', async () => (await row.count()) === 0, 30000);
  await page.selectOption('select[aria-label=state]', '');
  await waitFor('the job listed as cancelled', async () => (await row.count()) === 1 && (await row.locator('.state').textContent()) === 'cancelled', 30000);
  assert.deepEqual(page.errors, []);
  await page.context().close();
});

test('a two-point sweep fills in its flow-pattern map with two coloured points', async () => {
  const { sweep } = await api('POST', 'sweeps', {
    base: duct(0.02), label: 'browser map',
    grid: { axes: [{ path: 'fluid_blocks[0].velocity.x', values: ['0.16', '0.5'] }, { path: 'fluid_blocks[1].velocity.x', values: ['0.085'] }] },
  });
  const page = await openPage();
  await enterToken(page);
  await page.goto(`${base}/#/sweeps/${sweep.id}`);
  const filled = () => page.locator('circle.point').evaluateAll((cs) => cs.filter((c) => c.getAttribute('fill') !== 'none').length);
  await waitFor('two coloured points on the map', async () => (await filled()) === 2, 300000);
  const figure = await page.locator('[data-testid=sweep-figure]').textContent();
  assert.match(figure, /water velocity \(m\/s\)/);
  assert.match(figure, /oil velocity \(m\/s\)/);
  await page.screenshot({ path: path.join(OUT, 'sweep_map.png'), fullPage: true });
  assert.deepEqual(page.errors, []);
  await page.context().close();
});

test('a study plots its error against wall time and spacing, with its observed order', async () => {
  // Start-up plane Poiseuille (Morris et al. 1997) at 10 and 20 particles across, to its first sample.
  const poiseuille = {
    name: 'poiseuille_study', dimensions: 2, particle_spacing: 1e-4,
    smoothing: { kernel: 'KERNEL_WENDLAND_C2', coef_h: 1.2 },
    fluid: { density: 1000, sound_speed: 0.01, viscosity: { laminar: { kinematic_viscosity: 1e-6 } } },
    gravity: { x: 2e-4 },
    fluid_blocks: [{ box: { min: { x: 0, y: 0 }, max: { x: 1.2e-3, y: 1e-3 } } }],
    containers: [{ inner: { min: { x: 0, y: 0 }, max: { x: 1.2e-3, y: 1e-3 } }, walls: ['SIDE_Y_MIN', 'SIDE_Y_MAX'] }],
    domain: { box: { min: { x: 0, y: -0.5e-3 }, max: { x: 1.2e-3, y: 1.5e-3 } }, periodic_x: true },
    time: { end_time: 0.0225, output_interval: 0.0225, integrator: 'INTEGRATOR_SYMPLECTIC' },
    reference: { poiseuille: { sample_times: [0.0225] } },
  };
  const { sweep } = await api('POST', 'sweeps', {
    base: poiseuille, label: 'browser study', study_error: 'velocity_rel_l2_max',
    list: { points: [{ overrides: [{ path: 'particle_spacing', value: '1e-4' }] }, { overrides: [{ path: 'particle_spacing', value: '5e-5' }] }] },
  });
  const page = await openPage();
  await enterToken(page);
  await page.goto(`${base}/#/sweeps/${sweep.id}`);
  const order = await waitFor('the observed order', async () => {
    const t = await page.locator('[data-testid=observed-order]').textContent({ timeout: 1000 }).catch(() => '');
    const m = t.match(/velocity_rel_l2_max: (-?[0-9.]+)/);
    return m ? Number(m[1]) : null;
  }, 300000);
  assert.ok(Number.isFinite(order), `observed order ${order}`);
  assert.equal(await page.locator('circle.study-point').count(), 4, 'two points on each of the two plots');
  const figure = await page.locator('[data-testid=sweep-figure]').textContent();
  assert.match(figure, /wall time \(s\)/);
  assert.match(figure, /particle spacing \(m\)/);
  assert.match(figure, /slope 2/);
  await page.screenshot({ path: path.join(OUT, 'study.png'), fullPage: true });
  assert.deepEqual(page.errors, []);
  await page.context().close();
});

test('a running two-phase job draws by phase and is cancelled from its page', async () => {
  // The Rayleigh–Taylor case, coarse and run on into its nonlinear stage: fingers of the heavy
  // fluid by a quarter of a second.
  const caseText = readFileSync(path.join(CASES, 'rayleigh_taylor_2d.yaml'), 'utf8');
  const { job } = await api('POST', 'jobs', {
    caseText, label: 'two-phase, cancelled by the test',
    overrides: [{ path: 'particle_spacing', value: '2.5e-3' }, { path: 'time.end_time', value: '2' }, { path: 'time.output_interval', value: '0.01' }],
  });
  const page = await openPage();
  await enterToken(page);
  await page.goto(`${base}/#/jobs/${job.id}`);
  const frameTime = async () => {
    const m = (await page.locator('.view-status').textContent()).match(/^t = ([0-9.e+-]+) s/);
    return m ? Number(m[1]) : -1;
  };
  await waitFor('the two-phase job running and drawn past t = 0.3 s', async () =>
    (await page.locator('[data-testid=state]').textContent()) === 'running' && (await frameTime()) >= 0.3 && (await drawnPixels(page)) > 200, 240000);
  await page.selectOption('[data-testid=quantity]', 'phase');
  await page.screenshot({ path: path.join(OUT, 'two_phase_job.png') });
  await page.click('[data-testid=cancel-job]');
  await waitFor('the job cancelled', async () => (await page.locator('[data-testid=state]').textContent()) === 'cancelled', 60000);
  assert.deepEqual(page.errors, []);
  await page.context().close();
});
