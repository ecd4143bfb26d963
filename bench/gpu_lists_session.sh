#!/usr/bin/env bash
# GPU calls for the neighbour lists (build/gpu_bins.tar.xz carried; logs in $OUT). Each part fits
# one call of the device tool (600 s):
#   bash bench/gpu_lists_session.sh check      the gpu tests (GpuNeighbourLists.ListsRunAsCellsDo
#                                              among them), then the 2D 1.3M and 3D 1.2M dam
#                                              breaks on the lists and on the cells (same card)
#   bash bench/gpu_lists_session.sh anchors    every resolution of ANCHORS.md on the lists
#   bash bench/gpu_lists_session.sh yjunction  cases/y_junction_2d.yaml's 4 s on the lists
# Several parts may follow each other. SKIN (units of h, default 0.3) sets the lists' skin.
set -uo pipefail
out="${OUT:-gpu-out}"; mkdir -p "$out"
skin="${SKIN:-0.3}"
for part in "${@:-check}"; do
  echo "=== $part (skin $skin h)"
  case "$part" in
    check)
      SPH_TEST_TIMEOUT="${SPH_TEST_TIMEOUT:-120}" bash bench/gpu_carried_run.sh tests
      echo "--- lists"
      SPH_CUDA_NEIGHBOUR_SKIN="$skin" SPH_BENCH_TIMEOUT=100 bash bench/gpu_carried_run.sh bench/gpu_lists_pair.args
      echo "--- cells"
      SPH_CUDA_NEIGHBOUR_SKIN=0 SPH_BENCH_TIMEOUT=100 bash bench/gpu_carried_run.sh bench/gpu_lists_pair.args ;;
    anchors)
      SPH_CUDA_NEIGHBOUR_SKIN="$skin" SPH_BENCH_TIMEOUT=150 bash bench/gpu_carried_run.sh bench/gpu_lists.args ;;
    yjunction)
      SPH_CUDA_NEIGHBOUR_SKIN="$skin" SPH_BENCH_TIMEOUT="${SPH_YJ_TIMEOUT:-560}" \
        bash bench/gpu_carried_run.sh bench/gpu_yjunction.args ;;
    *) echo "unknown part '$part': check, anchors or yjunction" >&2; exit 2 ;;
  esac
done
