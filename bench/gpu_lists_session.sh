#!/usr/bin/env bash
# One GPU call for the neighbour lists (with build/gpu_bins.tar.xz carried): the gpu tests; if
# they pass, the 2D 1.3M and 3D 1.2M dam breaks and the Y-junction's 4 s on the lists
# (SPH_CUDA_NEIGHBOUR_SKIN=0.3; else on the cell walk, 0). Logs in $OUT.
set -uo pipefail
out="${OUT:-gpu-out}"; mkdir -p "$out"
SPH_TEST_TIMEOUT="${SPH_TEST_TIMEOUT:-120}" bash bench/gpu_carried_run.sh tests > "$out/tests.txt" 2>&1
cat "$out/tests.txt"
skin=0.3
grep -q "gpu tests exit 0" "$out/tests.txt" || skin=0
echo "=== neighbour skin: $skin h"
SPH_CUDA_NEIGHBOUR_SKIN="$skin" SPH_BENCH_TIMEOUT=100 bash bench/gpu_carried_run.sh bench/gpu_lists_pair.args
echo "=== y-junction"
SPH_CUDA_NEIGHBOUR_SKIN="$skin" SPH_BENCH_TIMEOUT="${SPH_YJ_TIMEOUT:-370}" bash bench/gpu_carried_run.sh bench/gpu_yjunction.args
