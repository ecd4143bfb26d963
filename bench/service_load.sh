#!/usr/bin/env bash
# A CPU job through sphd on an idle and on a loaded machine, with OpenMP's passive waits (sphd's
# default), with spinning ones (OMP_WAIT_POLICY=ACTIVE) and with the runtime's own default (spin
# a while, then sleep: OMP_WAIT_POLICY set empty, which sphd leaves alone), at 1 and at every core. "Loaded": one busy process per core beside the daemon, as on a shared host.
# Prints particle-steps/s of each; docs/performance.md has the figures.
#   bench/service_load.sh [BUILD_DIR] [CASE] [--set ...]
set -euo pipefail
build="${1:-build/release}"; case_file="${2:-cases/demo.yaml}"
shift $(( $# < 2 ? $# : 2 ))
sets=("--set" "time.end_time=0.05" "--set" "time.output_interval=0" "$@")
sphd="$build/server/sphd"; sphctl="$build/client/sphctl"
cores=$(nproc)
work="$(mktemp -d)"
hogs=()
daemon=""
cleanup() {
  for h in "${hogs[@]}"; do kill "$h" 2>/dev/null || true; done
  if [ -n "$daemon" ]; then kill -TERM "$daemon" 2>/dev/null || true; wait "$daemon" 2>/dev/null || true; fi
  rm -rf "$work"
}
trap cleanup EXIT

run_one() {  # policy threads -> particle-steps/s
  local policy=$1 threads=$2
  rm -rf "$work/data" "$work/port"
  OMP_WAIT_POLICY=${policy/default/} "$sphd" --listen 127.0.0.1:0 --port-file "$work/port" --data-dir "$work/data" --http-listen "" \
    --cpu-threads "$threads" --checkpoint-interval 0 > "$work/sphd.log" 2>&1 &
  daemon=$!
  for _ in $(seq 200); do [ -f "$work/port" ] && break; sleep 0.05; done
  SPH_SERVER="127.0.0.1:$(cat "$work/port")" "$sphctl" submit "$case_file" "${sets[@]}" --device cpu --watch --json \
    > "$work/out.json" 2> /dev/null
  kill -TERM "$daemon"; wait "$daemon" 2>/dev/null || true; daemon=""
  python3 -c "import json; print('%.3g' % json.load(open('$work/out.json'))['result']['particle_steps_per_s'])"
}

printf "%-8s %-8s %8s %16s\n" machine policy threads particle_steps_per_s
for load in idle loaded; do
  if [ $load = loaded ]; then
    for _ in $(seq "$cores"); do (while :; do :; done) & hogs+=($!); done
  fi
  for policy in PASSIVE ACTIVE default; do
    for threads in 1 "$cores"; do
      printf "%-8s %-8s %8s %16s\n" $load $policy "$threads" "$(run_one $policy "$threads")"
    done
  done
done
