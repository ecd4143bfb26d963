#!/usr/bin/env bash
# On the GPU machine, with build/gpu_bins.tar.xz carried (bench/pack_gpu_binaries.sh):
#   bench/gpu_carried_run.sh tests          the `gpu` tests (CPU against GPU); SPH_TEST_FILTER, a
#                                           gtest filter, runs some of them
#   bench/gpu_carried_run.sh validation     the validation cases on the GPU (coarse, as in CI)
#   bench/gpu_carried_run.sh ARGS_FILE      the benchmark lines of ARGS_FILE, as gpu_session.sh
#                                           reads them ("case CASE --set ..." lines: sph_bench_case)
# Several may follow each other in one call. Logs in $OUT. SPH_BINS_TAR names another pack of the
# same binaries (a variant build, bench/pack_gpu_binaries.sh BUILD_DIR OUT_TAR).
set -uo pipefail
out="${OUT:-gpu-out}"; mkdir -p "$out"
source "$(dirname "$0")/gpu_unpack.sh"
nvidia-smi --query-gpu=name,memory.total,driver_version,clocks.max.sm --format=csv > "$out/machine.txt" 2>&1
cat "$out/machine.txt"
for what in "${@:-bench/gpu_short.args}"; do
  case "$what" in
    tests)
      timeout "${SPH_TEST_TIMEOUT:-240}" "$bins/sph_gpu_tests" ${SPH_TEST_FILTER:+--gtest_filter="$SPH_TEST_FILTER"} \
        > "$out/gpu-tests.log" 2>&1
      echo "gpu tests exit $?"
      grep -E "OK \]|FAILED|Failure|PASSED|\[gpu\]|Expected|Which is" "$out/gpu-tests.log" | tail -40 ;;
    validation)
      SPH_TEST_DEVICE=cuda SPH_CASES_DIR="$PWD/cases" timeout "${SPH_VALIDATION_TIMEOUT:-300}" \
        "$bins/sph_validation_tests" > "$out/gpu-validation.log" 2>&1
      echo "gpu validation exit $?"
      grep -E "OK \]|FAILED|Failure|PASSED|\[validation\]|Expected|Which is" "$out/gpu-validation.log" | tail -80 ;;
    *)
      while read -r line; do
        [ -z "$line" ] && continue
        bin=sph_bench_dam_break
        case "$line" in case\ *) bin=sph_bench_case; line="${line#case }" ;; esac
        case "$line" in two_phase*) bin=sph_bench_two_phase; line="${line#two_phase}" ;; esac
        timeout "${SPH_BENCH_TIMEOUT:-120}" "$bins/$bin" $line --device cuda 2>&1 | tee -a "$out/bench.log"
      done < "$what" ;;
  esac
done
