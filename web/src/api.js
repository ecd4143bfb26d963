// The HTTP API of sphd (/api/v1/, protobuf's JSON mapping: lowerCamelCase names, int64 as
// strings, fields at their default left out), with the bearer token this tab was given.
const TOKEN_KEY = 'sphd.token';

export function token() {
  return sessionStorage.getItem(TOKEN_KEY) || '';
}
export function setToken(t) {
  if (t) sessionStorage.setItem(TOKEN_KEY, t);
  else sessionStorage.removeItem(TOKEN_KEY);
}

// A refused call: the HTTP status, the gRPC code and message, the fields at fault.
export class ApiError extends Error {
  constructor(status, body) {
    super(body.message || `HTTP ${status}`);
    this.status = status;
    this.code = body.code || '';
    this.reason = body.reason || '';
    this.violations = body.violations || [];
  }
}

const listeners = new Set();
// Called with every ApiError of status 401, so the page can ask for the token.
export function onUnauthorized(f) {
  listeners.add(f);
}

function headers(extra = {}) {
  const h = { ...extra };
  if (token()) h.Authorization = `Bearer ${token()}`;
  return h;
}

async function refusal(r) {
  const text = await r.text();
  let body;
  try {
    body = JSON.parse(text);
  } catch {
    body = { message: text || r.statusText };
  }
  const e = new ApiError(r.status, body);
  if (r.status === 401) for (const f of listeners) f(e);
  return e;
}

async function call(method, path, body) {
  const init = { method, headers: headers(body === undefined ? {} : { 'Content-Type': 'application/json' }), cache: 'no-store' };
  if (body !== undefined) init.body = JSON.stringify(body);
  const r = await fetch(`/api/v1/${path}`, init);
  if (!r.ok) throw await refusal(r);
  if (r.status === 204) return null;
  return r.json();
}

function query(params) {
  const q = new URLSearchParams();
  for (const [k, v] of Object.entries(params)) {
    if (Array.isArray(v)) v.forEach((x) => q.append(k, x));
    else if (v !== undefined && v !== '' && v !== null) q.set(k, v);
  }
  const s = q.toString();
  return s ? `?${s}` : '';
}

export const api = {
  listJobs: (params = {}) => call('GET', `jobs${query(params)}`).then((r) => r.jobs || []),
  getJob: (id) => call('GET', `jobs/${encodeURIComponent(id)}`).then((r) => r.job),
  // The case the job runs as sphd admitted it: every expression worked out.
  getJobCase: (id) => call('GET', `jobs/${encodeURIComponent(id)}`).then((r) => r.spec || {}),
  submitCase: (request) => call('POST', 'jobs', request),
  cancelJob: (id) => call('POST', `jobs/${encodeURIComponent(id)}:cancel`).then((r) => r.job),
  getSweep: (id) => call('GET', `sweeps/${encodeURIComponent(id)}`).then((r) => r.sweep),
  storedFrames: (id) => call('GET', `jobs/${encodeURIComponent(id)}/frames`).then((r) => r.times || []),
};

// A result file as a download the browser saves (the token rides in the header, not the URL).
export async function download(jobId, name) {
  const r = await fetch(`/api/v1/jobs/${encodeURIComponent(jobId)}/files/${encodeURIComponent(name)}`, { headers: headers() });
  if (!r.ok) throw await refusal(r);
  const url = URL.createObjectURL(await r.blob());
  const a = document.createElement('a');
  a.href = url;
  a.download = `${jobId}-${name}`;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10000);
}

// A frame in sphd's binary layout (server/include/sph/server/frame_encoding.hpp) as typed
// arrays over the bytes, no copy.
export function decodeFrame(buffer) {
  const v = new DataView(buffer);
  const magic = String.fromCharCode(v.getUint8(0), v.getUint8(1), v.getUint8(2), v.getUint8(3));
  if (magic !== 'SPHF' || v.getUint32(4, true) !== 1) throw new Error('not a frame of format SPHF 1');
  const n = v.getUint32(8, true);
  const phased = (v.getUint32(40, true) & 1) !== 0;
  let at = 48;
  const f32 = (count) => {
    const a = new Float32Array(buffer, at, count);
    at += 4 * count;
    return a;
  };
  const position = f32(3 * n);
  const speed = f32(n);
  const pressure = f32(n);
  const density = f32(n);
  const kind = new Int8Array(buffer, at, n);
  const phase = phased ? new Int8Array(buffer, at + n, n) : null;
  return {
    n,
    total: v.getUint32(12, true),
    time: v.getFloat64(16, true),
    index: Number(v.getBigInt64(24, true)),
    sequence: Number(v.getBigInt64(32, true)),
    position, speed, pressure, density, kind, phase,
  };
}

async function frameAt(path, signal) {
  const r = await fetch(`/api/v1/${path}`, { headers: headers(), signal, cache: 'no-store' });
  if (!r.ok) throw await refusal(r);
  const state = r.headers.get('X-Job-State') || '';
  if (r.status === 204) return { frame: null, state };
  return { frame: decodeFrame(await r.arrayBuffer()), state };
}

// Whether this daemon asks for a token (before any call that would be refused without one).
export async function dashboardConfig() {
  const r = await fetch('/dashboard.json', { cache: 'no-store' });
  return r.ok ? r.json() : { tokenRequired: true };
}

// The running job's next frame after event `after`: { frame (null when none came within the
// wait, or the job is not running), state (the job's) }.
export const liveFrame = (id, after, maxParticles, signal) =>
  frameAt(`jobs/${encodeURIComponent(id)}/frames:live${query({ afterSequence: after, maxParticles, waitS: 15 })}`, signal);
export const storedFrame = (id, index, maxParticles, signal) =>
  frameAt(`jobs/${encodeURIComponent(id)}/frames/${index}${query({ maxParticles })}`, signal).then((r) => r.frame);

// WatchJob as Server-Sent Events, read with fetch (EventSource cannot send the token): calls
// onEvent(JobEvent) for each, resumes after the last sequence number when the stream breaks,
// and returns once the final event came or `signal` aborted.
export async function watchJob(id, onEvent, signal) {
  let after = 0;
  for (;;) {
    if (signal.aborted) return;
    try {
      const r = await fetch(`/api/v1/jobs/${encodeURIComponent(id)}/events?heartbeatS=5`, {
        headers: headers({ 'Last-Event-ID': String(after) }),
        signal,
        cache: 'no-store',
      });
      if (!r.ok) throw await refusal(r);
      const reader = r.body.pipeThrough(new TextDecoderStream()).getReader();
      let buffer = '';
      for (;;) {
        const { value, done } = await reader.read();
        if (done) break;
        buffer += value;
        let cut;
        while ((cut = buffer.indexOf('\n\n')) >= 0) {
          const block = buffer.slice(0, cut);
          buffer = buffer.slice(cut + 2);
          let data = '', kind = 'message', seq = null;
          for (const line of block.split('\n')) {
            if (line.startsWith('data: ')) data += line.slice(6);
            else if (line.startsWith('event: ')) kind = line.slice(7);
            else if (line.startsWith('id: ')) seq = Number(line.slice(4));
          }
          if (kind === 'error') throw new ApiError(503, JSON.parse(data));
          if (!data) continue;
          const event = JSON.parse(data).event || {};
          if (seq !== null) after = Math.max(after, seq);
          onEvent(event);
          if (event.finished) return;
        }
      }
    } catch (e) {
      if (signal.aborted) return;
      if (e instanceof ApiError && (e.status === 401 || e.status === 404)) throw e;
    }
    await new Promise((ok) => setTimeout(ok, 2000));  // the daemon restarting: try again
  }
}
