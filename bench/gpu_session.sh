#!/usr/bin/env bash
# One GPU-machine session (the device tool): build natively with CUDA (no gRPC there), run the
# `gpu` tests, then the GPU benchmarks. Logs go to $OUT (or ./gpu-out).
#   bench/gpu_session.sh [tests|bench|all] [BENCH ARGS FILE]
set -uo pipefail
out="${OUT:-gpu-out}"
mkdir -p "$out"
out="$(cd "$out" && pwd)"
what="${1:-all}"
{
  nvidia-smi --query-gpu=name,memory.total,driver_version,clocks.max.sm --format=csv
  nvcc --version | tail -1
  cmake --version | head -1
} > "$out/machine.txt" 2>&1

build=build/gpu
spec=ON
for p in protoc; do command -v $p >/dev/null || spec=OFF; done
if ! cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DSPH_BUILD_SERVER=OFF -DSPH_BUILD_SPEC=$spec \
     -DCMAKE_CUDA_ARCHITECTURES=90 > "$out/configure.log" 2>&1; then
  spec=OFF
  cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DSPH_BUILD_SERVER=OFF -DSPH_BUILD_SPEC=OFF \
        -DCMAKE_CUDA_ARCHITECTURES=90 >> "$out/configure.log" 2>&1 || { tail -30 "$out/configure.log"; exit 1; }
fi
echo "spec=$spec" >> "$out/machine.txt"
# SPH_GPU_TARGETS: build only these (default: everything).
targets=()
for t in ${SPH_GPU_TARGETS:-}; do targets+=(--target "$t"); done
cmake --build "$build" -j 16 "${targets[@]}" > "$out/build.log" 2>&1 || { grep -E "error" -A5 "$out/build.log" | head -60; exit 1; }
echo "build ok ($(date +%T))"

if [ "$what" = tests ] || [ "$what" = all ]; then
  (cd "$build" && timeout "${SPH_TEST_TIMEOUT:-300}" ctest -L gpu -V > "$out/gpu-tests.log" 2>&1)
  grep -E "tests passed|Failed|Failure|\[gpu\]|\[precision\]|validation\] .*(on|error|_max|mean)|Expected|Which is" "$out/gpu-tests.log" | head -90
fi
if [ "$what" = bench ] || [ "$what" = all ]; then
  args="${2:-}"
  if [ -n "$args" ] && [ -f "$args" ]; then
    # A line is the dam-break bench's arguments, "two_phase ARGS" for the two-phase duct bench,
    # or "case CASE_FILE [--set ...]" for a whole case through sphctl (summary in $OUT/NAME.json).
    while read -r line; do
      [ -z "$line" ] && continue
      case "$line" in
        case\ *)
          set -- ${line#case }
          name=$(basename "$1" .yaml)
          timeout "${SPH_BENCH_TIMEOUT:-300}" "$build/client/sphctl" run --local "$@" --device cuda --plain \
            --out "build/gpu-runs/$name" 2>&1 | grep -v "^progress" | tail -12 | tee -a "$out/bench.log"
          cp "build/gpu-runs/$name/summary.json" "$out/$name.json" 2>/dev/null
          continue ;;
      esac
      bin=sph_bench_dam_break
      case "$line" in two_phase*) bin=sph_bench_two_phase; line="${line#two_phase}" ;; esac
      timeout "${SPH_BENCH_TIMEOUT:-300}" "$build/bench/$bin" $line --device cuda 2>&1 | tail -n +2 | tee -a "$out/bench.log"
    done < "$args"
  fi
fi
