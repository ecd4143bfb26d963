#!/usr/bin/env bash
# What the service adds to a run: the same case run by the engine alone (sphctl run --local)
# and through sphd (sphctl submit --watch, which also streams every progress event), end to end
# from the command to the final result, each REPEAT times; then the same through sphd with a
# second watcher taking frames. Prints wall times, particle-steps/s and the overhead.
#   bench/service_overhead.sh [BUILD_DIR] [REPEAT] [CASE] [--set ...]
# Goal: under 5%.
set -euo pipefail
build="${1:-build/release}"; repeat="${2:-3}"; case_file="${3:-cases/demo.yaml}"
shift $(( $# < 3 ? $# : 3 ))
sets=("--set" "time.end_time=0.5" "$@")
sphd="$build/server/sphd"; sphctl="$build/client/sphctl"
threads="${SPH_BENCH_THREADS:-$(nproc)}"
work="$(mktemp -d)"
trap 'kill -TERM $daemon 2>/dev/null || true; wait 2>/dev/null; rm -rf "$work"' EXIT

now() { date +%s.%N; }
field() { python3 -c "import json,sys; d=json.load(open('$1')); print(d$2)"; }

rm -f "$work/port"
"$sphd" --listen 127.0.0.1:0 --port-file "$work/port" --data-dir "$work/data" --http-listen "" --cpu-threads "$threads" \
  --checkpoint-interval 60 > "$work/sphd.log" 2>&1 &
daemon=$!
for _ in $(seq 200); do [ -f "$work/port" ] && break; sleep 0.05; done
export SPH_SERVER="127.0.0.1:$(cat "$work/port")"

printf "%-28s %6s %10s %10s %14s\n" mode run wall_s engine_s particle_steps_per_s
declare -A total
for mode in engine service service+frames; do
  total[$mode]=""
  for r in $(seq "$repeat"); do
    t0=$(now)
    case $mode in
      engine)
        "$sphctl" run --local "$case_file" "${sets[@]}" --threads "$threads" --device cpu --out "$work/local" --json \
          > "$work/out.json" 2> /dev/null
        engine=$(field "$work/out.json" '["wall_s"]'); ps=$(field "$work/out.json" '["particle_steps_per_s"]') ;;
      service|service+frames)
        if [ "$mode" = service+frames ]; then
          # A second client watching with frames of up to 100,000 particles, as a dashboard does.
          job=$("$sphctl" submit "$case_file" "${sets[@]}" --device cpu)
          "$sphctl" watch "$job" --frames 100000 --plain > "$work/frames.out" 2>&1 &
          "$sphctl" watch "$job" --json > "$work/out.json" 2> /dev/null
        else
          "$sphctl" submit "$case_file" "${sets[@]}" --device cpu --watch --json > "$work/out.json" 2> /dev/null
        fi
        engine=$(field "$work/out.json" '["result"]["wall_s"]'); ps=$(field "$work/out.json" '["result"]["particle_steps_per_s"]') ;;
    esac
    t1=$(now)
    wall=$(python3 -c "print(f'{$t1 - $t0:.3f}')")
    total[$mode]="${total[$mode]} $wall"
    printf "%-28s %6d %10s %10.3f %14.4g\n" "$mode" "$r" "$wall" "$engine" "$ps"
  done
done
python3 - "${total[engine]}" "${total[service]}" "${total[service+frames]}" <<'PY'
import statistics, sys
e, s, f = ([float(x) for x in a.split()] for a in sys.argv[1:])
for name, v in (("the service", s), ("the service with a second watcher taking frames", f)):
    print(f"overhead of {name}, end to end: median {100 * (statistics.median(v) / statistics.median(e) - 1):+.1f}%, "
          f"mean {100 * (statistics.mean(v) / statistics.mean(e) - 1):+.1f}%")
PY
