#!/usr/bin/env python3
"""What twenty dashboard pages cost a run: the same case run alone, then with N pages' worth of
traffic (each page's event stream, its frame poll at full size and the jobs list every 2 s, as
web/src/pages/job.js and jobs.js make them), alternating, twice each; the run's wall time from
its result, and the CPU seconds of sphd's threads (the run's, and all the others: serving).
Python's standard library only, so it runs wherever sphd does (the GPU machine too).

  bench/dashboard_watchers.py --sphd build/ci/server/sphd [--case cases/y_junction_2d.yaml]
      [--watchers 20] [--end-time 2e-3] [--output-interval 2e-4] [--device DEVICE_CPU]
      [--daemon-cpus 0] [--pairs 2]
Prints one JSON line per run on stderr and the summary on stdout.
"""
import argparse
import http.client
import json
import os
import subprocess
import tempfile
import threading
import time

p = argparse.ArgumentParser()
p.add_argument("--sphd", required=True)
p.add_argument("--case", default=os.path.join(os.path.dirname(__file__), "..", "cases", "y_junction_2d.yaml"))
p.add_argument("--watchers", type=int, default=20)
p.add_argument("--end-time", default="2e-3")
p.add_argument("--output-interval", default="2e-4")
p.add_argument("--device", default="DEVICE_CPU")
p.add_argument("--daemon-cpus", default="0", help="cores sphd may use (taskset -c); '' for any")
p.add_argument("--cpu-threads", default="1")
p.add_argument("--pairs", type=int, default=2)
a = p.parse_args()

work = tempfile.mkdtemp(prefix="sph-watchers-")
cmd = [a.sphd, "--listen", "127.0.0.1:0", "--port-file", f"{work}/port", "--http-listen", "127.0.0.1:0",
       "--http-port-file", f"{work}/http_port", "--data-dir", f"{work}/data", "--cpu-threads", a.cpu_threads,
       "--progress-interval", "0.5"]
if a.daemon_cpus:
    cmd = ["taskset", "-c", a.daemon_cpus] + cmd
log = open(f"{work}/sphd.log", "w")
daemon = subprocess.Popen(cmd, stdout=log, stderr=log)
for _ in range(600):
    if os.path.exists(f"{work}/port"):
        break
    time.sleep(0.1)
port = int(open(f"{work}/http_port").read())


def call(method, path, body=None):
    c = http.client.HTTPConnection("127.0.0.1", port, timeout=120)
    c.request(method, "/api/v1/" + path, body=None if body is None else json.dumps(body),
              headers={"Content-Type": "application/json"})
    r = c.getresponse()
    data = r.read()
    if r.status != 200:
        raise RuntimeError(f"{method} {path}: {r.status} {data[:300]!r}")
    return json.loads(data)


def thread_cpu(pid):
    """CPU seconds of each thread of `pid` (utime + stime)."""
    out = {}
    for tid in os.listdir(f"/proc/{pid}/task"):
        try:
            stat = open(f"/proc/{pid}/task/{tid}/stat").read()
            rest = stat[stat.rindex(")") + 2:].split()
            out[tid] = (int(rest[11]) + int(rest[12])) / os.sysconf("SC_CLK_TCK")
        except OSError:
            pass  # the thread ended meanwhile
    return out


class Watcher:
    """One page: its event stream, its frame poll, the jobs list."""

    def __init__(self, job_id, stop):
        self.bytes = 0
        self.frames = 0
        self.threads = [threading.Thread(target=f, args=(job_id, stop), daemon=True) for f in (self.events, self.poll, self.jobs)]
        for t in self.threads:
            t.start()

    def events(self, job_id, stop):
        c = http.client.HTTPConnection("127.0.0.1", port, timeout=60)
        c.request("GET", f"/api/v1/jobs/{job_id}/events")
        r = c.getresponse()
        while not stop.is_set():
            chunk = r.read1(65536)
            if not chunk:
                return
            self.bytes += len(chunk)

    def poll(self, job_id, stop):
        after = 0
        c = http.client.HTTPConnection("127.0.0.1", port, timeout=60)
        while not stop.is_set():
            c.request("GET", f"/api/v1/jobs/{job_id}/frames:live?afterSequence={after}&maxParticles=400000&waitS=15")
            r = c.getresponse()
            body = r.read()
            if r.status == 204:
                if r.getheader("X-Job-State") != "JOB_STATE_RUNNING":
                    return
                continue
            after = int.from_bytes(body[32:40], "little", signed=True)
            self.bytes += len(body)
            self.frames += 1

    def jobs(self, job_id, stop):
        c = http.client.HTTPConnection("127.0.0.1", port, timeout=60)
        while not stop.is_set():
            c.request("GET", "/api/v1/jobs?limit=500")
            self.bytes += len(c.getresponse().read())
            stop.wait(2)


text = open(a.case).read()
overrides = [{"path": "time.output_interval", "value": a.output_interval}, {"path": "time.end_time", "value": a.end_time}]
runs = []
try:
    for n in [0, a.watchers] * a.pairs:
        job_id = call("POST", "jobs", {"caseText": text, "overrides": overrides, "device": a.device})["job"]["id"]
        while call("GET", f"jobs/{job_id}")["job"]["state"] == "JOB_STATE_QUEUED":
            time.sleep(0.1)
        before = thread_cpu(daemon.pid)
        last = dict(before)
        stop = threading.Event()
        watchers = [Watcher(job_id, stop) for _ in range(n)]
        while True:
            last.update(thread_cpu(daemon.pid))  # the run's thread is gone once the job ends
            job = call("GET", f"jobs/{job_id}")["job"]
            if job["state"] not in ("JOB_STATE_QUEUED", "JOB_STATE_RUNNING"):
                break
            time.sleep(1)
        stop.set()
        deltas = sorted((v - before.get(k, 0) for k, v in last.items()), reverse=True)
        r = job.get("result", {})
        runs.append({"watchers": n, "state": job["state"], "device": r.get("device"), "wall_s": r.get("wallS"),
                     "steps": int(r.get("steps", 0)), "particles": int(r.get("particles", 0)),
                     "run_cpu_s": round(deltas[0], 2), "serving_cpu_s": round(sum(deltas[1:]), 2),
                     "frames_served": sum(w.frames for w in watchers), "mb_served": round(sum(w.bytes for w in watchers) / 1e6, 1)})
        print(json.dumps(runs[-1]), file=os.sys.stderr, flush=True)
finally:
    daemon.terminate()
    daemon.wait()

alone = [r for r in runs if r["watchers"] == 0]
watched = [r for r in runs if r["watchers"] > 0]
mean = lambda rs, k: sum(x[k] for x in rs) / len(rs)
print(json.dumps({
    "bench": "dashboard watchers", "case": os.path.basename(a.case), "runs": runs,
    "wall_slowdown_percent_of_fastest": round((min(r["wall_s"] for r in watched) / min(r["wall_s"] for r in alone) - 1) * 100, 2),
    "wall_slowdown_percent_of_means": round((mean(watched, "wall_s") / mean(alone, "wall_s") - 1) * 100, 2),
    "serving_cpu_s_added": round(mean(watched, "serving_cpu_s") - mean(alone, "serving_cpu_s"), 2),
}))
