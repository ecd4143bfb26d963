// How fast the dashboard shows a frame, against a real sphd on 127.0.0.1: a frame of CASE
// (default the Y-junction, ~270,000 particles) from the daemon's writing it (its event marker)
// to the page's drawing it, in headless Chromium; and the frames per second of panning it
// (Chromium's software renderer on a machine without a GPU). sphd runs on core 0, this script
// and the browser on the others. What watching costs a run: bench/dashboard_watchers.py.
// Usage: node bench/dashboard_latency.mjs --sphd build/ci/server/sphd [--case cases/y_junction_2d.yaml]
//        [--seconds 60]
import { spawn, execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, openSync, readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { cpus, tmpdir } from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const arg = (name, fallback) => {
  const i = process.argv.indexOf(`--${name}`);
  return i > 0 ? process.argv[i + 1] : fallback;
};
const SPHD = arg('sphd', path.join(here, '../build/ci/server/sphd'));
const CASE = arg('case', path.join(here, '../cases/y_junction_2d.yaml'));
const SECONDS = Number(arg('seconds', 60));
const sleep = (ms) => new Promise((ok) => setTimeout(ok, ms));
const cores = cpus().length;
const daemonCore = '0', watcherCores = cores > 1 ? `1-${cores - 1}` : '0';

async function startDaemon() {
  const work = mkdtempSync(path.join(tmpdir(), 'sph-dash-bench-'));
  const log = openSync(path.join(work, 'sphd.log'), 'w');
  const d = spawn('taskset', ['-c', daemonCore, SPHD, '--listen', '127.0.0.1:0', '--port-file', path.join(work, 'port'),
    '--http-listen', '127.0.0.1:0', '--http-port-file', path.join(work, 'http_port'), '--data-dir', path.join(work, 'data'),
    '--cpu-threads', '1', '--progress-interval', '0.5'], { stdio: ['ignore', log, log] });
  for (let i = 0; i < 300 && !existsSync(path.join(work, 'port')); ++i) await sleep(100);
  const base = `http://127.0.0.1:${readFileSync(path.join(work, 'http_port'), 'utf8').trim()}`;
  return { d, base, work };
}
async function stopDaemon({ d }) {
  d.kill('SIGTERM');
  await new Promise((ok) => d.once('exit', ok));
}

const post = async (base, route, body) => {
  const r = await fetch(`${base}/api/v1/${route}`, { method: 'POST', headers: { 'Content-Type': 'application/json' }, body: JSON.stringify(body) });
  if (!r.ok) throw new Error(`${route}: ${r.status} ${await r.text()}`);
  return r.json();
};
const submit = (base, overrides) => post(base, 'jobs', { caseText: readFileSync(CASE, 'utf8'), overrides, device: 'DEVICE_CPU' }).then((r) => r.job.id);
async function latency() {
  const require = createRequire(path.join(here, '../web/package.json'));
  const { chromium } = require('playwright-core');
  const daemon = await startDaemon();
  // Frames often: every few steps of the Y-junction, so that several come within a minute.
  const id = await submit(daemon.base, [{ path: 'time.output_interval', value: '2e-4' }, { path: 'time.end_time', value: '1' }]);
  const browser = await chromium.launch({
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
    args: ['--no-sandbox', '--disable-quic', '--no-first-run', '--disable-background-networking', '--disable-component-update',
      '--disable-sync', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
  });
  const page = await (await browser.newContext({ viewport: { width: 1280, height: 800 } })).newPage();
  await page.goto(`${daemon.base}/#/jobs/${id}`);
  let timings = [];
  for (let i = 0; i < SECONDS * 2 && timings.length < 6; ++i) {
    await sleep(500);
    timings = await page.evaluate(() => window.sphdFrameTimings || []);
  }
  // Panning: 60 drags of 5 px, each drawn, timed in the page.
  const box = await page.locator('canvas.particles').boundingBox();
  const t0 = Date.now();
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  for (let k = 0; k < 60; ++k) await page.mouse.move(box.x + box.width / 2 + 5 * (k + 1), box.y + box.height / 2);
  await page.mouse.up();
  await page.evaluate(() => new Promise((ok) => requestAnimationFrame(ok)));
  const fps = 60 / ((Date.now() - t0) / 1000);
  const renderer = await page.locator('canvas.particles').getAttribute('data-renderer');
  await browser.close();
  await post(daemon.base, `jobs/${id}:cancel`, {});
  await stopDaemon(daemon);
  const ms = timings.map((t) => t.ms).sort((a, b) => a - b);
  console.log(JSON.stringify({
    bench: 'dashboard frame latency', case: path.basename(CASE), particles: timings[0]?.particles, frames: ms.length,
    latency_ms_median: ms[Math.floor(ms.length / 2)], latency_ms_max: ms[ms.length - 1], pan_fps: +fps.toFixed(1), renderer,
  }));
}

execFileSync('taskset', ['-pc', watcherCores, String(process.pid)], { stdio: 'ignore' });
await latency();
