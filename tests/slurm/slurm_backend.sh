#!/usr/bin/env bash
# sphd's Slurm backend against a real Slurm (local_cluster.sh: slurmctld and slurmd on this host):
#   1. a 3-point sweep through Slurm ends with the same results as through the local backend;
#   2. a job cancelled with sphctl is gone from squeue and ends cancelled;
#   3. a node killed mid-run (slurmd, its steps and the worker, SIGKILL): the job is sent to Slurm
#      again and, once the node is back, completes from its checkpoint;
#   4. sphd killed (-9) while a Slurm job runs, and restarted: it follows the job to its end;
#      slurmctld stopped while a job runs and another is submitted, then started: both complete;
#   5. refusals: a partition Slurm lacks (at start), a time limit over the partition's (the job
#      fails with Slurm's reason, it does not stay queued), a data folder sphd cannot write;
#      what one job asks (its time limit in its batch script; a partition Slurm lacks: the job
#      fails with sbatch's message).
# Exit 77 (ctest: skipped) with the reason where Slurm cannot start here.
#   slurm_backend.sh SPHCTL SPHD CASES_DIR WORK_DIR
set -euo pipefail
sphctl="$1"; sphd="$2"; cases="$3"; work="$4"
rm -rf "$work"; mkdir -p "$work"
here=$(dirname "$0")
# shellcheck source=local_cluster.sh
. "$here/local_cluster.sh"
daemon=""
cleanup() { [ -n "$daemon" ] && kill -9 "$daemon" 2>/dev/null; cluster_stop; }
trap cleanup EXIT
fail() {
  echo "FAIL: $*" >&2
  for f in "$work"/*.log "$CLUSTER_DIR/slurmctld.log"; do [ -f "$f" ] && { echo "--- $f" >&2; tail -15 "$f" >&2; }; done
  exit 1
}
set +e
cluster_start "$work/cluster"; rc=$?
set -e
[ $rc -eq 0 ] || exit 77
CLUSTER_JOBS="$work/slurm-data/jobs"

port=$(free_port)
export SPH_SERVER="127.0.0.1:$port"
# start_daemon DATA_DIR LOG [flags...]
start_daemon() {
  local data="$1" log="$2"; shift 2
  rm -f "$work/port"
  "$sphd" --listen "$SPH_SERVER" --data-dir "$data" --port-file "$work/port" --http-listen "" --cpu-threads 1 \
    --checkpoint-interval 1 --progress-interval 0.2 "$@" >> "$log" 2>&1 &
  daemon=$!
  for _ in $(seq 3000); do [ -f "$work/port" ] && return; kill -0 $daemon 2>/dev/null || fail "sphd exited: $(tail -3 "$log")"; sleep 0.1; done  # as long as it runs, 300 s at most
  fail "sphd did not start"
}
stop_daemon() { kill -TERM "$daemon"; wait "$daemon" || fail "sphd exit status $?"; daemon=""; }
slurm_daemon() { start_daemon "$work/slurm-data" "$work/sphd-slurm.log" --backend slurm --config "$work/slurm.yaml" "$@"; }
cat > "$work/slurm.yaml" <<YAML
slurm_partition: debug
slurm_gpu_gres: ""
slurm_poll_interval_s: 0.25
slurm_max_requeues: 2
YAML
job_field() { "$sphctl" show "$1" --json | python3 -c "import json,sys; j=json.load(sys.stdin); print(j$2)"; }
wait_for() {  # wait_for SECONDS DESCRIPTION COMMAND...
  local t="$1" what="$2"; shift 2
  for _ in $(seq $((t * 5))); do "$@" && return 0; sleep 0.2; done
  fail "waited ${t}s for $what"
}
running_with_progress() { [ "$(job_field "$1" '.get("state")')" = JOB_STATE_RUNNING ] &&
  python3 -c "import sys; sys.exit(0 if float('$(job_field "$1" '.get("progress", 0)')') > $2 else 1)"; }

# 1. The same 3-point sweep through each backend: the same steps and the same numbers.
cat > "$work/sweep.yaml" <<YAML
case: $cases/demo.yaml
label: backends
grid:
  particle_spacing: [0.05]
  time.end_time: [0.02, 0.03, 0.04]
YAML
results() {  # the sweep's points, by end time: particles, steps, t_end, max density error
  "$sphctl" list --json | python3 -c '
import json, sys
jobs = [j for j in json.load(sys.stdin).get("jobs", []) if j.get("label") == "backends"]
assert len(jobs) == 3, jobs
for j in sorted(jobs, key=lambda j: j["result"]["t_end"]):
    assert j["state"] == "JOB_STATE_COMPLETED", j
    r = j["result"]
    print(r["particles"], r["steps"], r["t_end"], r["max_density_error"])'
}
start_daemon "$work/local-data" "$work/sphd-local.log"
out=$("$sphctl" sweep "$work/sweep.yaml" --watch) || fail "local sweep: $out"
local_results=$(results)
stop_daemon
slurm_daemon
t0=$(date +%s.%N)
out=$("$sphctl" sweep "$work/sweep.yaml" --watch) || fail "Slurm sweep: $out"
t1=$(date +%s.%N)
grep -q "3 completed, 0 failed or cancelled, of 3" <<< "$out" || fail "Slurm sweep: $out"
slurm_results=$(results)
[ "$local_results" = "$slurm_results" ] || fail "results differ: local
$local_results
Slurm
$slurm_results"
n_slurm=$(grep -c "handed to Slurm as job" "$work/sphd-slurm.log")
[ "$n_slurm" -eq 3 ] || fail "expected 3 Slurm jobs, the log names $n_slurm"
echo "ok 1: 3-point sweep through Slurm in $(python3 -c "print(round($t1 - $t0, 1))") s, results identical to the local backend's"

# A run of about 20 s on one core (8,000 particles).
long_job() { "$sphctl" submit "$cases/demo.yaml" --set particle_spacing=0.02 --set time.end_time="$1"; }

# 2. Cancel: sphctl cancel → scancel; gone from squeue, the job cancelled.
job=$(long_job 1.0)
wait_for 60 "$job to run" running_with_progress "$job" 0.01
sid=$(job_field "$job" '["cluster_job"]')
"$sphctl" cancel "$job" > /dev/null || fail "cancel exit $?"
gone() { [ -z "$(squeue -h -j "$sid" -t PENDING,RUNNING,COMPLETING -o %i 2>/dev/null)" ]; }
wait_for 30 "Slurm job $sid to leave squeue" gone
cancelled() { [ "$(job_field "$job" '["state"]')" = JOB_STATE_CANCELLED ]; }
wait_for 30 "$job to be cancelled" cancelled
echo "ok 2: cancelled job $job (Slurm job $sid) is gone from squeue"

# 3. The node dies mid-run: the job is sent again and completes from its checkpoint.
job=$(long_job 0.5)
wait_for 60 "$job to run" running_with_progress "$job" 0.15
sid=$(job_field "$job" '["cluster_job"]')
slurmd_kill
requeued() { [ "$(job_field "$job" '.get("requeues", 0)')" = 1 ]; }
wait_for 120 "$job to be sent to Slurm again after its node failed" requeued
slurmd_start || fail "slurmd did not come back"
completed() { [ "$(job_field "${1:-$job}" '["state"]')" = JOB_STATE_COMPLETED ]; }
wait_for 120 "$job to complete after its requeue" completed
grep -q "Slurm job $sid ended NODE_FAIL" "$work/sphd-slurm.log" || fail "no NODE_FAIL in the log"
grep -q "resum" "$work/slurm-data/jobs/$job/job.log" || fail "the second attempt did not resume from a checkpoint: $(cat "$work/slurm-data/jobs/$job/job.log")"
echo "ok 3: node killed under Slurm job $sid: requeued as $(job_field "$job" '["cluster_job"]'), completed from its checkpoint"

# 4. sphd killed while its Slurm job runs, then started again: it follows the job to its end.
job=$(long_job 0.4)
wait_for 60 "$job to run" running_with_progress "$job" 0.1
kill -9 "$daemon"; wait "$daemon" 2>/dev/null || true; daemon=""
sleep 2
slurm_daemon
out=$("$sphctl" watch "$job") || fail "watch after the restart: $out"
grep -q ": completed$" <<< "$out" || fail "not completed after the restart: $out"
grep -q "following Slurm job .* again" "$work/sphd-slurm.log" || fail "the restarted sphd did not say it follows the job"
n_progress=$(grep -c "^progress " <<< "$out" || true)
echo "ok 4: sphd killed and restarted mid-run: job $job completed, watched to its end ($n_progress progress events)"

# 4b. slurmctld stops while a job runs, a job is submitted meanwhile, and slurmctld comes back.
job=$(long_job 0.3)
wait_for 60 "$job to run" running_with_progress "$job" 0.05
kill -TERM "$(cat "$CLUSTER_DIR/slurmctld.pid")"
for _ in $(seq 50); do sinfo > /dev/null 2>&1 || break; sleep 0.2; done
late=$(long_job 0.02)
sleep 3
[ "$(job_field "$late" '["state"]')" = JOB_STATE_QUEUED ] || fail "a job submitted while slurmctld was down did not stay queued: $(job_field "$late" '["state"]')"
slurmctld -f "$SLURM_CONF" || fail "slurmctld did not start again"
wait_for 120 "$job to complete across the slurmctld restart" completed "$job"
wait_for 120 "$late, submitted while slurmctld was down, to complete" completed "$late"
echo "ok 4b: slurmctld stopped and started: the running job $job and the one submitted meanwhile ($late) completed"
stop_daemon

# 5. Refusals.
set +e
out=$("$sphd" --listen 127.0.0.1:0 --data-dir "$work/x" --http-listen "" --backend slurm --slurm-partition nosuch 2>&1); rc=$?
set -e
[ $rc -ne 0 ] && grep -q "slurm_partition: 'nosuch' is not a partition of this cluster (sinfo lists: debug)" <<< "$out" ||
  fail "an unknown partition: rc $rc: $out"
slurm_daemon --slurm-time-limit 2:00:00
job=$(long_job 0.1)
failed() { [ "$(job_field "$job" '["state"]')" = JOB_STATE_FAILED ]; }
wait_for 30 "$job to fail on the partition's time limit" failed
msg=$(job_field "$job" '["result"]["failure"]["message"]')
grep -q "PartitionTimeLimit" <<< "$msg" || fail "time limit: $msg"
[ -z "$(squeue -h -j "$(job_field "$job" '["cluster_job"]')" -t PENDING -o %i 2>/dev/null)" ] || fail "still pending in Slurm"
stop_daemon
mkdir -p "$work/ro"
chmod 755 "$work/ro"
set +e
out=$(setpriv --reuid=nobody --regid=nogroup --clear-groups "$sphd" --listen 127.0.0.1:0 --data-dir "$work/ro/data" \
  --http-listen "" --backend slurm 2>&1); rc=$?
set -e
[ $rc -ne 0 ] && grep -q "$work/ro/data" <<< "$out" || fail "an unwritable data_dir: rc $rc: $out"
slurm_daemon
job=$("$sphctl" submit "$cases/demo.yaml" --set particle_spacing=0.05 --set time.end_time=0.01 --time-limit 5)
wait_for 60 "$job, with its own time limit, to complete" completed "$job"
grep -q "^#SBATCH --time=5$" "$work/slurm-data/jobs/$job/job.sbatch" || fail "the job's time limit is not in its batch script"
job=$("$sphctl" submit "$cases/demo.yaml" --set particle_spacing=0.05 --set time.end_time=0.01 --partition nosuch)
wait_for 30 "$job, in a partition Slurm lacks, to fail" failed
msg2=$(job_field "$job" '["result"]["failure"]["message"]')
grep -q "Slurm refused the job: .*Invalid partition name" <<< "$msg2" || fail "unknown partition of one job: $msg2"
stop_daemon
echo "ok 5: refused: unknown partition at start; a time limit over the partition's fails the job ($msg); unwritable data_dir; a job's own time limit reaches sbatch, and its unknown partition fails it ($msg2)"
