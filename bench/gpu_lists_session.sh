#!/usr/bin/env bash
# GPU calls for the neighbour lists (build/gpu_bins.tar.xz carried; logs in $OUT). Each part fits
# one call of the device tool (600 s):
#   bash bench/gpu_lists_session.sh check      the gpu tests (GpuNeighbourLists.ListsRunAsCellsDo
#                                              among them), then the 2D 1.3M and 3D 1.2M dam
#                                              breaks on the lists and on the cells (same card)
#   bash bench/gpu_lists_session.sh anchors    every resolution of docs/performance.md on the lists
#   bash bench/gpu_lists_session.sh yjunction  cases/y_junction_2d.yaml's 4 s (it has an outlet, so it walks
#                                              cells at any SKIN), cancelled after 480 s wall with its
#                                              summary (gpu_yjunction.args); SPH_YJ_TIMEOUT kills it sooner
#   bash bench/gpu_lists_session.sh verify     every gpu test (the lists' two-phase runs among them),
#                                              then the Y-junction: what the lists' default and
#                                              the ducts' runs wait for (about 9 minutes)
#   bash bench/gpu_lists_session.sh lists      the lists' own GPU test, then the 2D and 3D pair on
#                                              the lists and on the cells: the least that decides
#                                              the default (about 3 minutes)
#   bash bench/gpu_lists_session.sh short      for a call with little device time left: the lists'
#                                              own GPU test; the 2D and 3D pair on the lists (on the
#                                              cells if the test failed); the Y-junction until END_S
#                                              seconds into the call; then the other GPU tests and the
#                                              pair on the cells, if time is left
# Several parts may follow each other. SKIN (units of h, default 0.3) sets the lists' skin.
set -uo pipefail
out="${OUT:-gpu-out}"; mkdir -p "$out"
skin="${SKIN:-0.3}"
# The lists' own GPU test; the 2D and 3D dam-break pair at skin $1 (0: the cells), $2 s a run.
lists_test() { SPH_TEST_FILTER='GpuNeighbourLists.*' SPH_TEST_TIMEOUT=90 bash bench/gpu_carried_run.sh tests; }
pair() {
  echo "--- pair, skin $1 h$([ "$1" = 0 ] && echo ' (cells)')"
  SPH_CUDA_NEIGHBOUR_SKIN="$1" SPH_BENCH_TIMEOUT="$2" bash bench/gpu_carried_run.sh bench/gpu_lists_pair.args
}
# The Y-junction, killed after $1 s at most.
yjunction() { SPH_BENCH_TIMEOUT="$1" bash bench/gpu_carried_run.sh bench/gpu_yjunction.args; }
for part in "${@:-check}"; do
  echo "=== $part (skin $skin h)"
  case "$part" in
    check)
      SPH_TEST_TIMEOUT="${SPH_TEST_TIMEOUT:-120}" bash bench/gpu_carried_run.sh tests
      pair "$skin" 100; pair 0 100 ;;
    lists)
      lists_test; pair "$skin" 60; pair 0 60 ;;
    anchors)
      SPH_CUDA_NEIGHBOUR_SKIN="$skin" SPH_BENCH_TIMEOUT=150 bash bench/gpu_carried_run.sh bench/gpu_lists.args ;;
    short)
      end="${END_S:-560}"
      left() { echo $((end - SECONDS)); }
      lists_test | tee "$out/lists-test.txt"
      pair_skin="$skin"; grep -q "gpu tests exit 0" "$out/lists-test.txt" || pair_skin=0
      pair "$pair_skin" 60
      # timeout 0 would mean no limit: each run below needs a minute left at least.
      if [ "$(left)" -gt 60 ]; then echo "--- y-junction until ${end} s"; yjunction "$(left)"; fi
      if [ "$(left)" -gt 60 ]; then pair 0 60; fi
      if [ "$(left)" -gt 60 ]; then SPH_TEST_TIMEOUT="$(left)" bash bench/gpu_carried_run.sh tests; fi ;;
    verify)
      SPH_TEST_TIMEOUT=90 bash bench/gpu_carried_run.sh tests; yjunction 500 ;;
    yjunction)
      yjunction "${SPH_YJ_TIMEOUT:-560}" ;;
    *) echo "unknown part '$part': check, lists, anchors, yjunction, verify or short" >&2; exit 2 ;;
  esac
done
