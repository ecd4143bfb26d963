#!/usr/bin/env bash
# One device call for a candidate build (carry build/gpu_cand.tar.xz with the baseline and the
# variants named in VARIANTS): its gpu tests, the Y-junction's 4 s on it (cancelled with its
# summary after YJ_S seconds of wall time, default 360), then the 2D 1.3M and 3D 1.2M dam breaks
# on the baseline, each variant and the baseline again while AB_S seconds last (default 110:
# the baseline and one variant). About 580 s. Logs in $OUT.
#   VARIANTS=build/gpu_cand.tar.xz bash bench/gpu_candidate_call.sh
set -uo pipefail
out="${OUT:-gpu-out}"; mkdir -p "$out"
cand=build/gpu_cand.tar.xz
echo "=== tests on $cand"
SPH_BINS_TAR="$cand" SPH_TEST_TIMEOUT=100 bash bench/gpu_carried_run.sh tests | tail -30
echo "=== y-junction on $cand at $SECONDS s"
echo "case cases/y_junction_2d.yaml --wall-limit ${YJ_S:-360}" > "$out/yjunction.args"
SPH_BINS_TAR="$cand" SPH_BENCH_TIMEOUT=$(( ${YJ_S:-360} + 40 )) bash bench/gpu_carried_run.sh "$out/yjunction.args" |
  grep --line-buffered -v "^\s*$" | tail -14
echo "=== dam breaks at $SECONDS s"
head -1 bench/gpu_ab.args > "$out/ab.args"; tail -1 bench/gpu_ab.args >> "$out/ab.args"
AB_ARGS="$out/ab.args" AB_NEED=40 END_S=${AB_S:-110} bash bench/gpu_tuning_session.sh ab
