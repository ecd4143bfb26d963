#!/usr/bin/env bash
# Runs sweep files through sphd and sphctl on a machine without this project's packages (the GPU
# machine: build/gpu-dash.tar.xz from bench/pack_sphd.sh, carried), as a user would:
# `sphctl sweep FILE --device cuda`, the jobs followed to their end, then `sphctl regime-map`.
#   bench/gpu_sweep.sh SWEEP_FILE[:X_FIELD:Y_FIELD] ...
# Resumable: the daemon's data stays in SPH_SWEEP_DATA (default runs/gpu-sweeps, ignored by git,
# so it is kept on a machine that stays warm between calls). Each sweep is submitted once; at
# SPH_SWEEP_DEADLINE_S seconds (default 540) sphd is stopped, its running job checkpointed, and
# the next call of the same command goes on where this one stopped. What each job gave (its
# record and result as JSON, its summary.json and log, a picture of its last frame) and each
# finished sweep's map go to $OUT.
# SPH_SWEEP_DEVICE: cuda (default) or cpu, to try it here.
set -uo pipefail
cd "$(dirname "$0")/.."
out="${OUT:-gpu-out}"; mkdir -p "$out"
data="${SPH_SWEEP_DATA:-runs/gpu-sweeps}"; mkdir -p "$data"
deadline="${SPH_SWEEP_DEADLINE_S:-540}"
device="${SPH_SWEEP_DEVICE:-cuda}"
started=$(date +%s)
if [ "$device" = cuda ]; then
  nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv > "$out/machine.txt" 2>&1
  [ -x /tmp/gpu-dash/sphd ] || tar -xJf build/gpu-dash.tar.xz -C /tmp
  sphd=/tmp/gpu-dash/run-sphd; sphctl=/tmp/gpu-dash/run-sphctl
else
  sphd="${SPHD:-build/ci/server/sphd}"; sphctl="${SPHCTL:-build/ci/client/sphctl}"
fi
rm -f "$data/port"
"$sphd" --listen 127.0.0.1:0 --port-file "$data/port" --http-listen "" --data-dir "$data/daemon" \
  --checkpoint-interval 30 --progress-interval 10 >> "$data/sphd.log" 2>&1 &
daemon=$!
for _ in $(seq 300); do [ -s "$data/port" ] && break; sleep 0.2; done
[ -s "$data/port" ] || { echo "sphd did not start:"; tail -20 "$data/sphd.log"; exit 1; }
export SPH_SERVER="127.0.0.1:$(cat "$data/port")"
echo "sphd on $SPH_SERVER, data in $data, $(cat "$out/machine.txt" 2>/dev/null | tail -1)"

sweeps=()
for arg in "$@"; do
  file="${arg%%:*}"; name="$(basename "$file" .yaml)"
  if [ ! -s "$data/$name.sweep" ]; then
    "$sphctl" sweep "$file" --device "$device" --json > "$data/$name.submitted.json" \
      || { echo "$file: refused"; cat "$data/$name.submitted.json"; continue; }
    python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["id"])' "$data/$name.submitted.json" > "$data/$name.sweep"
    echo "$file: sweep $(cat "$data/$name.sweep") submitted"
  fi
  sweeps+=("$arg")
done

unfinished() {  # jobs of sweep $1 still queued or running
  "$sphctl" list --sweep "$1" --state queued running --json 2>/dev/null \
    | python3 -c 'import json,sys; print(len(json.load(sys.stdin).get("jobs", [])))'
}
for arg in "${sweeps[@]}"; do
  file="${arg%%:*}"; name="$(basename "$file" .yaml)"; id="$(cat "$data/$name.sweep")"
  while [ "$(unfinished "$id")" != 0 ]; do
    if [ $(( $(date +%s) - started )) -ge "$deadline" ]; then break 2; fi
    sleep 5
  done
  mkdir -p "$out/$name"
  axes=(); IFS=: read -r _ x y <<< "$arg"
  [ -n "${x:-}" ] && axes=(--x "$x" --y "$y")
  "$sphctl" regime-map "$id" "${axes[@]}" -o "$out/$name/map" > "$out/$name/regime-map.txt" 2>&1
  echo "$file: sweep $id finished"; cat "$out/$name/regime-map.txt"
done

pictures="$(mktemp -d)"; mkdir "$pictures/sph"; touch "$pictures/sph/__init__.py"
cp client/python/sph/frames.py client/python/sph/pictures.py "$pictures/sph/"
for arg in "${sweeps[@]}"; do  # what each job gave so far, finished or not
  file="${arg%%:*}"; name="$(basename "$file" .yaml)"; id="$(cat "$data/$name.sweep")"
  mkdir -p "$out/$name"
  "$sphctl" show "$id" > "$out/$name/sweep.txt" 2>&1
  "$sphctl" list --sweep "$id" --json > "$out/$name/jobs.json" 2>&1
  for job in $(python3 -c 'import json,sys; [print(j["id"]) for j in json.load(open(sys.argv[1])).get("jobs", [])]' "$out/$name/jobs.json"); do
    "$sphctl" show "$job" --json > "$out/$name/$job.json" 2>&1
    for f in summary.json job.log; do
      [ -f "$data/daemon/jobs/$job/$f" ] && cp "$data/daemon/jobs/$job/$f" "$out/$name/$job.$f"
    done
    # A finished job's last frame, coloured by phase (client/python/sph/pictures.py, run from a
    # copy of its two modules: the GPU machine has NumPy, h5py and Pillow but not the client's stubs).
    if [ -f "$data/daemon/jobs/$job/summary.json" ] && [ -f "$data/daemon/jobs/$job/frames.h5" ] \
       && [ ! -s "$data/$job.png" ]; then
      PYTHONPATH="$pictures" python3 -m sph.pictures "$data/daemon/jobs/$job/frames.h5" -o "$data/$job.png" 2>&1
    fi
    [ -s "$data/$job.png" ] && cp "$data/$job.png" "$out/$name/$job.png"
  done
  "$sphctl" list --sweep "$id" 2>&1 | tee "$out/$name/jobs.txt"  # the sweep's JSON stays in sweep.txt
done
kill -TERM "$daemon"; wait "$daemon"
cp "$data/sphd.log" "$out/sphd.log"
echo "stopped after $(( $(date +%s) - started )) s"
