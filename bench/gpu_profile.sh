#!/usr/bin/env bash
# On the GPU machine, with build/gpu_bins.tar.xz carried (bench/pack_gpu_binaries.sh): Nsight
# Compute over the 3D dam break (dp 0.0045, two wall layers, ~1.17M particles), in two passes:
#   1. every kernel of a few steps, SpeedOfLight only: where a step's time goes (durations);
#   2. the fluid pass in depth: occupancy, launch statistics (registers), memory and warp stalls.
#   bash bench/gpu_profile.sh [3d|2d]     → $OUT/ncu-steps-*.txt, $OUT/ncu-fluid-*.txt
set -uo pipefail
out="${OUT:-gpu-out}"; mkdir -p "$out"
bins=/tmp/sph_bins
if [ ! -x "$bins/sph_bench_dam_break" ]; then mkdir -p "$bins" && tar xJf build/gpu_bins.tar.xz -C "$bins"; fi
export LD_LIBRARY_PATH="$bins/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
what="${1:-3d}"
if [ "$what" = 3d ]; then args="3d --dp 0.0045 --time 0.004 --layers 2"; else args="2d --dp 0.00125 --time 0.001"; fi
# Skip the first steps (scene upload, warm-up), then one step's kernels: a step launches ~15-30.
timeout 120 ncu --clock-control none --launch-skip 300 --launch-count 60 --section SpeedOfLight \
  "$bins/sph_bench_dam_break" $args --device cuda > "$out/ncu-steps-$what.txt" 2>&1
echo "ncu steps exit $?"
grep -E "^  [a-z_]+.*\(|Duration|Memory Throughput|Compute \(SM\) Throughput" "$out/ncu-steps-$what.txt" | head -150 > "$out/ncu-steps-$what-short.txt"
timeout 150 ncu --clock-control none --kernel-name regex:fluid_pass --launch-skip 10 --launch-count 1 \
  --section SpeedOfLight --section Occupancy --section LaunchStats --section MemoryWorkloadAnalysis \
  --section WarpStateStats --section ComputeWorkloadAnalysis --section SchedulerStats --section InstructionStats \
  "$bins/sph_bench_dam_break" $args --device cuda > "$out/ncu-fluid-$what.txt" 2>&1
echo "ncu fluid exit $?"
grep -v "^==PROF==" "$out/ncu-fluid-$what.txt" | grep -E "Duration|Throughput|Registers|Occupancy|Stall|Hit Rate|Warp Cycles|Block Limit|Issued|Eligible|Executed Ipc" | head -60
