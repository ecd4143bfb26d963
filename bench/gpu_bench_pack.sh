# Sourced by the GPU-side call scripts (gpu_candidate_call.sh, gpu_tuning_session.sh): the one way
# they time a carried pack on an args file, each kept line prefixed with the pack's name so that
# the packs of one A/B stay apart in a single log.
#   bench_pack PACK.tar.xz ARGS_FILE TIMEOUT_PER_RUN_S
bench_pack() {
  local name; name="$(basename "$1" .tar.xz)"
  SPH_BINS_TAR="$1" SPH_BENCH_TIMEOUT="$3" bash bench/gpu_carried_run.sh "$2" 2>&1 |
    grep --line-buffered -E "steps/s|neighbours|stopped|^NVIDIA" | sed -u "s|^|$name |"
}
