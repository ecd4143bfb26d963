#!/usr/bin/env bash
# What the Slurm backend costs a job against the local one, on one machine: a one-node Slurm
# (tests/slurm/local_cluster.sh) and sphd in front of it, then sphd alone. For each backend:
# REPEAT single tiny jobs, each timed from the submit to its first progress event and from its
# last progress event to `completed` (the daemon's event stream, read as it comes), then a
# 20-point sweep of the same tiny case, from the submit to the last point's end.
#   bench/backend_overhead.sh [BUILD_DIR] [REPEAT]     (as root; Debian's slurm-wlm and munge)
set -euo pipefail
build="${1:-build/release}"; repeat="${2:-5}"
root="$(cd "$(dirname "$0")/.." && pwd)"
sphd="$build/server/sphd"; sphctl="$build/client/sphctl"
work="$(mktemp -d)"
# shellcheck source=../tests/slurm/local_cluster.sh
. "$root/tests/slurm/local_cluster.sh"
daemon=""
trap '[ -n "$daemon" ] && kill -9 $daemon 2>/dev/null; cluster_stop; rm -rf "$work"' EXIT
cluster_start "$work/cluster" || { echo "no Slurm here"; exit 1; }
CLUSTER_JOBS="$work/slurm/jobs"
tiny=(--set particle_spacing=0.05 --set time.end_time=0.01)

start_daemon() {  # DATA_DIR [flags...]
  local data="$1"; shift
  rm -f "$work/port" "$work/http"
  "$sphd" --listen 127.0.0.1:0 --port-file "$work/port" --http-listen 127.0.0.1:0 --http-port-file "$work/http" \
    --data-dir "$data" --cpu-threads 2 --cpu-threads-per-job 1 --web-root none "$@" > "$data.log" 2>&1 &
  daemon=$!
  for _ in $(seq 200); do [ -f "$work/port" ] && break; sleep 0.05; done
  export SPH_SERVER="127.0.0.1:$(cat "$work/port")"
}

# One job: seconds from the submit to the first progress event, and from the run's end (its last
# file written: summary.json by a local run, outcome.pb by a Slurm worker) to the final event
# (the job recorded as ended), as the HTTP event stream delivers them.
time_job() {
  python3 - "$sphctl" "$(cat "$work/http")" "$1" "$root/cases/demo.yaml" "${tiny[@]}" <<'PY'
import http.client, os, subprocess, sys, time
sphctl, port, data, case, sets = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4], sys.argv[5:]
t0 = time.time()
job = subprocess.run([sphctl, "submit", case, *sets], check=True, capture_output=True, text=True).stdout.strip()
c = http.client.HTTPConnection("127.0.0.1", port, timeout=120)
c.request("GET", f"/api/v1/jobs/{job}/events")
r = c.getresponse()
first = last = end = None
buf = b""
while end is None:
    chunk = r.read1(65536)
    if not chunk:
        break
    buf += chunk
    while b"\n\n" in buf:
        event, buf = buf.split(b"\n\n", 1)
        now = time.time()
        if b'"progress"' in event:
            first = first or now
            last = now
        if b'"finished"' in event:
            end = now
run_end = max(os.stat(f"{data}/jobs/{job}/{f}").st_mtime for f in ("summary.json", "outcome.pb")
              if os.path.exists(f"{data}/jobs/{job}/{f}"))
print(f"{first - t0:.3f} {end - run_end:.3f}")
PY
}

sweep_file="$work/sweep.yaml"
python3 - "$root/cases/demo.yaml" > "$sweep_file" <<'PY'
import sys
print(f"case: {sys.argv[1]}\nlabel: bench\ngrid:\n  particle_spacing: [0.05]")
print("  time.end_time: [" + ", ".join(f"{0.01 + 0.0005 * k:.4f}" for k in range(20)) + "]")
PY

printf "%-8s %-28s %8s %8s %8s\n" backend measure median min max
for backend in local slurm; do
  if [ $backend = slurm ]; then
    start_daemon "$work/slurm" --backend slurm --slurm-gpu-gres ""
  else
    start_daemon "$work/local"
  fi
  runs=()
  for _ in $(seq "$repeat"); do runs+=("$(time_job "$work/$backend")"); done
  t0=$(date +%s.%N)
  "$sphctl" sweep "$sweep_file" --watch > "$work/sweep-$backend.out" || { tail "$work/sweep-$backend.out"; exit 1; }
  t1=$(date +%s.%N)
  python3 - "$backend" "$t0" "$t1" "${runs[@]}" <<'PY'
import statistics, sys
backend, t0, t1, runs = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), [tuple(map(float, r.split())) for r in sys.argv[4:]]
for k, name in ((0, "submit to first progress, s"), (1, "run's end to completed, s")):
    v = [r[k] for r in runs]
    print(f"{backend:8s} {name:28s} {statistics.median(v):8.3f} {min(v):8.3f} {max(v):8.3f}")
print(f"{backend:8s} {'20-point sweep, s':28s} {t1 - t0:8.2f}")
PY
  kill -TERM "$daemon"; wait "$daemon" || true; daemon=""
done
