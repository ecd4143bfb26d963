#!/usr/bin/env bash
# One call of the device tool made of several steps under one wall-clock budget, everything they
# write kept in one archive ($OUT/batch.tar.gz: the tool brings back at most 8 files, two folders
# deep), their summaries on stdout.
#   bash bench/gpu_batch.sh STEP ...
#     checks                   the `gpu` tests and the validation cases on the card, side by side
#                              (correctness only: no timing is read from them)
#     sweep:FILE[:X:Y][,FILE…]  bench/gpu_sweep.sh on those sweep files (resumable on a warm machine)
#     set:SET                  bench/run.sh SET (a set of bench/sets.txt) with the pack SPH_BINS_TAR
#     profile:WHAT             bench/gpu_profile.sh WHAT (2d, 3d, yjunction)
#     ab:SET[:CAND:BASE]       bench/run.sh ab over that set of bench/sets.txt: the candidate pack
#                              CAND (default build/gpu_cand.tar.xz) against BASE (build/gpu_bins.tar.xz)
# SPH_BATCH_S: the seconds the whole command may take (default 570, under the tool's 600); each
# step gets what is left, less 25 s kept for the archive. Needs the packs carried:
# build/gpu_bins.tar.xz (bench/pack_gpu_binaries.sh) and, for sweeps, build/gpu-dash.tar.xz
# (bench/pack_sphd.sh).
set -uo pipefail
cd "$(dirname "$0")/.."
final="${OUT:-gpu-out}"; mkdir -p "$final"
work="$(mktemp -d)"; budget="${SPH_BATCH_S:-570}"; start=$SECONDS
left() { echo $(( budget - (SECONDS - start) - 25 )); }
nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv,noheader > "$work/machine.txt" 2>&1
echo "card: $(cat "$work/machine.txt"); commit $(git rev-parse --short HEAD 2>/dev/null || echo '?')"
for step in "$@"; do
  [ "$(left)" -gt 30 ] || { echo "== $step: skipped, $(left) s left"; continue; }
  echo "== $step ($(left) s left)"
  case "$step" in
    checks)
      mkdir -p "$work/tests" "$work/validation"
      source bench/gpu_unpack.sh; unpack "${SPH_BINS_TAR:-build/gpu_bins.tar.xz}"  # once, before the two use it
      t=$(( $(left) < 240 ? $(left) : 240 ))
      OMP_NUM_THREADS=8 OUT="$work/tests" SPH_TEST_TIMEOUT="$t" bash bench/run.sh tests > "$work/tests/summary.txt" 2>&1 &
      OMP_NUM_THREADS=8 OUT="$work/validation" SPH_VALIDATION_TIMEOUT="$t" bash bench/run.sh validation \
        > "$work/validation/summary.txt" 2>&1 &
      wait
      cat "$work/tests/summary.txt" "$work/validation/summary.txt" ;;
    sweep:*)
      mkdir -p "$work/sweeps"
      IFS=, read -r -a files <<< "${step#sweep:}"
      OUT="$work/sweeps" SPH_SWEEP_DEADLINE_S="$(( $(left) - 20 ))" bash bench/gpu_sweep.sh "${files[@]}" ;;
    ab:*)
      IFS=: read -r _ set cand base <<< "$step"
      mkdir -p "$work/ab-$set"
      SPH_BINS_TAR="${base:-build/gpu_bins.tar.xz}" CAND="${cand:-build/gpu_cand.tar.xz}" SPH_AB_SET="$set" \
        OUT="$work/ab-$set" SPH_BENCH_TIMEOUT=$(( $(left) / 4 )) bash bench/run.sh ab | tail -40 ;;
    set:*)
      mkdir -p "$work/set-${step#set:}"
      OUT="$work/set-${step#set:}" SPH_BENCH_TIMEOUT=$(( $(left) / 3 )) bash bench/run.sh "${step#set:}" | tail -40 ;;
    profile:*)
      mkdir -p "$work/profile"
      OUT="$work/profile" SPH_PROFILE_TIMEOUT="$(( $(left) / 2 ))" bash bench/gpu_profile.sh "${step#profile:}" ;;
    *) echo "unknown step '$step'" ;;
  esac
done
tar czf "$final/batch.tar.gz" -C "$work" . && echo "archive: $(du -h "$final/batch.tar.gz" | cut -f1), $((SECONDS - start)) s"
