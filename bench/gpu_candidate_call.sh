#!/usr/bin/env bash
# One device call for a candidate build against the baseline, ordered so that a call cut at its
# limit (a short device budget) still brings back the most telling results; logs in $OUT. Carry
# the candidate (CAND, default build/gpu_cand.tar.xz) and the baseline build/gpu_bins.tar.xz,
# both from bench/pack_gpu_binaries.sh.
#   1. the gpu tests on the candidate (CPU agreement);
#   2. each line of bench/gpu_ab.args on the candidate, then on the baseline, the largest first
#      (2D 5.1M, the size nearest the 2× DualSPHysics goal), then 3D 1.2M, then 2D 1.3M;
#   3. the Y-junction's 4 s, with what is left of END_S (default 575) seconds, on the candidate,
#      or on the baseline if the candidate failed its tests.
#   CAND=build/gpu_new.tar.xz bash bench/gpu_candidate_call.sh
set -uo pipefail
out="${OUT:-gpu-out}"; mkdir -p "$out"
end="${END_S:-575}"
cand="${CAND:-build/gpu_cand.tar.xz}"; base=build/gpu_bins.tar.xz
source "$(dirname "$0")/gpu_bench_pack.sh"
echo "=== tests on $cand"
SPH_BINS_TAR="$cand" SPH_TEST_TIMEOUT=60 bash bench/gpu_carried_run.sh tests > "$out/tests.txt" 2>&1
tail -6 "$out/tests.txt"
yj_pack="$cand"
grep -q "gpu tests exit 0" "$out/tests.txt" || yj_pack="$base"
for line in 2 3 1; do
  sed -n "${line}p" bench/gpu_ab.args > "$out/ab_line$line.args"
  bench_pack "$cand" "$out/ab_line$line.args" 40
  bench_pack "$base" "$out/ab_line$line.args" 40
  echo "at $SECONDS s"
done
wall=$((end - SECONDS))
echo "case cases/y_junction_2d.yaml --wall-limit $wall" > "$out/yjunction.args"
echo "=== y-junction on $yj_pack, wall limit $wall s"
SPH_BINS_TAR="$yj_pack" SPH_BENCH_TIMEOUT=$((wall + 20)) bash bench/gpu_carried_run.sh "$out/yjunction.args" > "$out/yjunction.txt" 2>&1
tail -20 "$out/yjunction.txt"
echo "=== done at $SECONDS s"
