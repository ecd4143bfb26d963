#!/usr/bin/env bash
# One device call that weighs variant builds against the baseline on the same card: the packs
# carried (carry: ["build/gpu_bins.tar.xz", "build/gpu_variant.tar.xz", ...]; make each variant's
# with bench/pack_gpu_binaries.sh BUILD_DIR build/gpu_NAME.tar.xz; VARIANTS lists them, default
# build/gpu_variant.tar.xz). Parts, in the order given:
#   tests     the gpu tests on the baseline, then on each variant (CPU agreement)
#   profile   bench/gpu_profile.sh 2d and 3d on the baseline: each kernel's share of a step
#   ab        AB_ARGS (default bench/gpu_ab.args) on the baseline, each variant, the baseline again
#             (each run only while AB_NEED seconds, default 90, are left)
#   skin      the 3D case of gpu_ab.args on the baseline at SKINS (units of h; default 0.2 0.15)
# A part is skipped once fewer than its seconds are left of END_S (default 560) into the call.
#   bash bench/gpu_tuning_session.sh tests profile ab skin
set -uo pipefail
out="${OUT:-gpu-out}"; mkdir -p "$out"
end="${END_S:-560}"
base=build/gpu_bins.tar.xz; variants=${VARIANTS:-build/gpu_variant.tar.xz}
left() { echo $((end - SECONDS)); }
# Runs "$@" if at least $1 seconds are left.
if_time() {
  local need="$1"; shift
  if [ "$(left)" -lt "$need" ]; then echo "--- skipped (only $(left) s left): $*"; return; fi
  "$@"
}
source "$(dirname "$0")/gpu_bench_pack.sh"
for part in "$@"; do
  echo "=== $part at $SECONDS s"
  case "$part" in
    tests)
      for t in "$base" $variants; do
        echo "--- $(basename "$t" .tar.xz)"
        if_time 100 env SPH_BINS_TAR="$t" SPH_TEST_TIMEOUT=90 bash bench/gpu_carried_run.sh tests | tail -25
      done ;;
    profile)
      if_time 120 bash bench/gpu_profile.sh 2d
      if_time 120 bash bench/gpu_profile.sh 3d ;;
    ab)
      for t in "$base" $variants "$base"; do if_time "${AB_NEED:-90}" bench_pack "$t" "${AB_ARGS:-bench/gpu_ab.args}" 60; done ;;
    skin)
      grep '^3d' "${AB_ARGS:-bench/gpu_ab.args}" > "$out/skin.args"
      for s in ${SKINS:-0.2 0.15}; do
        echo "--- skin $s h"
        ( export SPH_CUDA_NEIGHBOUR_SKIN="$s"; if_time 40 bench_pack "$base" "$out/skin.args" 40 )
      done ;;
    *) echo "unknown part '$part': tests, profile, ab or skin" >&2; exit 2 ;;
  esac
done
echo "=== done at $SECONDS s"
