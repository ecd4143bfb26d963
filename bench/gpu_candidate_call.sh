#!/usr/bin/env bash
# One device call for a candidate build against the baseline, ordered so that a call cut at its
# limit (a short device budget) still brings back the most telling results; logs in $OUT. Carry
# the candidate (CAND, default build/gpu_cand.tar.xz) and the baseline build/gpu_bins.tar.xz,
# both from bench/pack_gpu_binaries.sh.
#   1. the gpu tests on the candidate (CPU agreement); if they fail the baseline runs the rest;
#   2. each line of bench/gpu_ab.args on the candidate, then on the baseline, 2D 5.1M first (the
#      size still under 2× DualSPHysics), then 3D 1.2M, then 2D 1.3M;
#   3. the Y-junction's 4 s on the winner, with what is left of END_S (default 575) seconds.
#   CAND=build/gpu_new.tar.xz bash bench/gpu_candidate_call.sh
set -uo pipefail
out="${OUT:-gpu-out}"; mkdir -p "$out"
end="${END_S:-575}"
cand="${CAND:-build/gpu_cand.tar.xz}"; base=build/gpu_bins.tar.xz
bench_line() {  # pack, args file
  SPH_BINS_TAR="$1" SPH_BENCH_TIMEOUT=40 bash bench/gpu_carried_run.sh "$2" 2>&1 |
    grep -E "steps/s|stopped|^NVIDIA" | sed "s|^|$(basename "$1" .tar.xz) |"
}
echo "=== tests on $cand"
SPH_BINS_TAR="$cand" SPH_TEST_TIMEOUT=60 bash bench/gpu_carried_run.sh tests > "$out/tests.txt" 2>&1
tail -6 "$out/tests.txt"
winner="$cand"
grep -q "gpu tests exit 0" "$out/tests.txt" || winner="$base"
for line in 2 3 1; do
  sed -n "${line}p" bench/gpu_ab.args > "$out/ab_line$line.args"
  bench_line "$cand" "$out/ab_line$line.args"
  bench_line "$base" "$out/ab_line$line.args"
  echo "at $SECONDS s"
done
wall=$((end - SECONDS))
echo "case cases/y_junction_2d.yaml --wall-limit $wall" > "$out/yjunction.args"
echo "=== y-junction on $winner, wall limit $wall s"
SPH_BINS_TAR="$winner" SPH_BENCH_TIMEOUT=$((wall + 20)) bash bench/gpu_carried_run.sh "$out/yjunction.args" > "$out/yjunction.txt" 2>&1
tail -20 "$out/yjunction.txt"
echo "=== done at $SECONDS s"
