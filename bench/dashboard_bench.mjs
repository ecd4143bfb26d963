// What the dashboard costs and how fast it is, against a real sphd on 127.0.0.1:
//   latency  a frame of CASE (default the Y-junction, ~270,000 particles) from the daemon's
//            writing it (its event marker) to the page's drawing it, in headless Chromium; and
//            the frames per second of panning it (Chromium's software renderer here).
//   watchers the run's wall time alone, then with N pages' worth of traffic (N = 20: each its
//            event stream, its frame poll at full size and the jobs list every 2 s, as the job
//            page and the jobs page make them), the daemon on one core and the watchers on the
//            other, so that the difference is what serving them costs the run; and, since the
//            wall time of a shared machine varies by more than that, the CPU time of sphd's
//            threads: the run's own, and all the others' (serving), against the run's.
// Usage: node bench/dashboard_bench.mjs --sphd build/ci/server/sphd [--case cases/y_junction_2d.yaml]
//        [--mode latency|watchers|both] [--watchers 20] [--seconds 60]
import { spawn, execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, openSync, readdirSync, readFileSync } from 'node:fs';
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
const MODE = arg('mode', 'both');
const WATCHERS = Number(arg('watchers', 20));
const SECONDS = Number(arg('seconds', 60));
const sleep = (ms) => new Promise((ok) => setTimeout(ok, ms));
const cores = cpus().length;
const daemonCore = '0', watcherCores = cores > 1 ? `1-${cores - 1}` : '0';

async function startDaemon() {
  const work = mkdtempSync(path.join(tmpdir(), 'sph-dash-bench-'));
  const log = openSync(path.join(work, 'sphd.log'), 'w');
  // The daemon and its run on core 0 (one thread); this script and the browser elsewhere.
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
const get = async (base, route) => (await fetch(`${base}/api/v1/${route}`)).json();
const submit = (base, overrides) => post(base, 'jobs', { caseText: readFileSync(CASE, 'utf8'), overrides, device: 'DEVICE_CPU' }).then((r) => r.job.id);
async function waitState(base, id, states, timeoutS) {
  for (let i = 0; i < timeoutS * 5; ++i) {
    const j = (await get(base, `jobs/${id}`)).job;
    if (states.includes(j.state)) return j;
    await sleep(200);
  }
  throw new Error(`job ${id} not ${states} after ${timeoutS} s`);
}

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

// One page's worth of traffic: the event stream, the frame poll at full size, the jobs list.
function watcher(base, id, stop) {
  let bytes = 0, frames = 0;
  const events = (async () => {
    const r = await fetch(`${base}/api/v1/jobs/${id}/events`, { signal: stop });
    for (const reader = r.body.getReader(); ;) {
      const { value, done } = await reader.read();
      if (done) return;
      bytes += value.length;
    }
  })().catch(() => {});
  const poll = (async () => {
    let after = 0;
    while (!stop.aborted) {
      const r = await fetch(`${base}/api/v1/jobs/${id}/frames:live?afterSequence=${after}&maxParticles=400000&waitS=15`, { signal: stop });
      if (r.status === 204) {
        if (r.headers.get('X-Job-State') !== 'JOB_STATE_RUNNING') return;
        continue;
      }
      const b = new DataView(await r.arrayBuffer());
      after = Number(b.getBigInt64(32, true));
      bytes += b.byteLength;
      ++frames;
    }
  })().catch(() => {});
  const list = (async () => {
    while (!stop.aborted) {
      bytes += (await (await fetch(`${base}/api/v1/jobs?limit=500`, { signal: stop })).text()).length;
      await sleep(2000);
    }
  })().catch(() => {});
  return { done: Promise.all([events, poll, list]), stats: () => ({ bytes, frames }) };
}

// CPU seconds of each of sphd's threads (Linux: /proc/PID/task/TID/stat, utime + stime).
function threadCpu(pid) {
  const out = new Map();
  for (const tid of readdirSync(`/proc/${pid}/task`)) {
    try {
      const f = readFileSync(`/proc/${pid}/task/${tid}/stat`, 'utf8');
      const rest = f.slice(f.lastIndexOf(')') + 2).split(' ');
      out.set(tid, (Number(rest[11]) + Number(rest[12])) / 100);
    } catch {
      // the thread ended meanwhile
    }
  }
  return out;
}
// The run's thread (the one that worked most) and every other thread (serving), in CPU seconds.
function cpuSplit(before, after) {
  const d = [...after].map(([tid, s]) => s - (before.get(tid) || 0)).sort((a, b) => b - a);
  return { run_cpu_s: +d[0].toFixed(2), serving_cpu_s: +d.slice(1).reduce((a, b) => a + b, 0).toFixed(2) };
}

async function watchers() {
  const daemon = await startDaemon();
  // A fixed amount of work: the steps the case takes to end_time, with frames every few steps.
  const overrides = [{ path: 'time.output_interval', value: '2e-4' }, { path: 'time.end_time', value: arg('end-time', '4e-3') }];
  const runs = [];
  for (const n of [0, WATCHERS, 0, WATCHERS]) {
    const id = await submit(daemon.base, overrides);
    await waitState(daemon.base, id, ['JOB_STATE_RUNNING'], 120);
    const cpu0 = threadCpu(daemon.d.pid);
    // Sampled each second: the run's thread is gone once the job has ended.
    const cpu1 = new Map(cpu0);
    const sampler = setInterval(() => threadCpu(daemon.d.pid).forEach((v, k) => cpu1.set(k, v)), 1000);
    const stop = new AbortController();
    const ws = Array.from({ length: n }, () => watcher(daemon.base, id, stop.signal));
    const job = await waitState(daemon.base, id, ['JOB_STATE_COMPLETED', 'JOB_STATE_FAILED'], 3600);
    clearInterval(sampler);
    threadCpu(daemon.d.pid).forEach((v, k) => cpu1.set(k, v));
    const cpu = cpuSplit(cpu0, cpu1);
    stop.abort();
    const stats = ws.map((w) => w.stats());
    runs.push({ watchers: n, wall_s: Number(job.result.wallS), ...cpu, steps: Number(job.result.steps), particles: Number(job.result.particles),
      frames_served: stats.reduce((a, s) => a + s.frames, 0), mb_served: +(stats.reduce((a, s) => a + s.bytes, 0) / 1e6).toFixed(1) });
    console.error(JSON.stringify(runs[runs.length - 1]));
  }
  await stopDaemon(daemon);
  const alone = Math.min(runs[0].wall_s, runs[2].wall_s), watched = Math.min(runs[1].wall_s, runs[3].wall_s);
  // On one core, what serving takes is what the run loses: its share of the run's CPU time.
  const w = runs.filter((r) => r.watchers > 0), a = runs.filter((r) => r.watchers === 0);
  const serving = w.reduce((s, r) => s + r.serving_cpu_s, 0) / w.length - a.reduce((s, r) => s + r.serving_cpu_s, 0) / a.length;
  const run = a.reduce((s, r) => s + r.run_cpu_s, 0) / a.length;
  console.log(JSON.stringify({ bench: 'dashboard watchers', case: path.basename(CASE), runs,
    wall_slowdown_percent: +((watched / alone - 1) * 100).toFixed(2), serving_cpu_percent_of_run: +((serving / run) * 100).toFixed(2) }));
}

execFileSync('taskset', ['-pc', watcherCores, String(process.pid)], { stdio: 'ignore' });
if (MODE === 'latency' || MODE === 'both') await latency();
if (MODE === 'watchers' || MODE === 'both') await watchers();
