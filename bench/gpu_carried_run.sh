#!/usr/bin/env bash
# On the GPU machine, with build/gpu_bins.tar.xz carried (bench/pack_gpu_binaries.sh): the `gpu`
# tests (CPU against GPU), then the benchmark lines of ARGS FILE (as gpu_session.sh reads them;
# no "case" lines: sphctl is not packed). Logs in $OUT.
#   bench/gpu_carried_run.sh [ARGS FILE] (default bench/gpu_short.args)
set -uo pipefail
out="${OUT:-gpu-out}"; mkdir -p "$out"
bins=/tmp/sph_bins; mkdir -p "$bins" && tar xJf build/gpu_bins.tar.xz -C "$bins"
nvidia-smi --query-gpu=name,memory.total,driver_version,clocks.max.sm --format=csv > "$out/machine.txt" 2>&1
cat "$out/machine.txt"
timeout "${SPH_TEST_TIMEOUT:-240}" "$bins/sph_gpu_tests" > "$out/gpu-tests.log" 2>&1
echo "gpu tests exit $?"
grep -E "OK \]|FAILED|Failure|PASSED|\[gpu\]|Expected|Which is" "$out/gpu-tests.log" | tail -40
while read -r line; do
  [ -z "$line" ] && continue
  case "$line" in case\ *) continue ;; esac
  bin=sph_bench_dam_break
  case "$line" in two_phase*) bin=sph_bench_two_phase; line="${line#two_phase}" ;; esac
  timeout "${SPH_BENCH_TIMEOUT:-120}" "$bins/$bin" $line --device cuda 2>&1 | tail -n +2 | tee -a "$out/bench.log"
done < "${1:-bench/gpu_short.args}"
