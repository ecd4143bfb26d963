# A one-node Slurm cluster on this host, for tests: munged, slurmctld and slurmd from Debian's
# slurm-wlm, on loopback ports with a slurm.conf generated under DIR, stopped by PID. Sourced:
#   cluster_start DIR   exports SLURM_CONF; returns 77 (and says why) where Slurm cannot start
#   slurmd_kill         the node dies: slurmd, its step daemons and the jobs' processes, by SIGKILL
#   slurmd_start        the node comes back
#   cluster_stop        everything started here, by PID
# Root is needed (slurmd starts jobs as their users); CI and tests/run run as root.

free_port() { python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }

cluster_start() {
  CLUSTER_DIR="$1"
  for b in munged slurmctld slurmd sbatch squeue scancel sinfo; do
    command -v "$b" > /dev/null || { echo "SKIP: $b is not installed (Debian's slurm-wlm and munge: deploy/install-deps)"; return 77; }
  done
  [ "$(id -u)" = 0 ] || { echo "SKIP: a test Slurm cluster needs root (slurmd runs jobs as their users)"; return 77; }
  rm -rf "$CLUSTER_DIR"
  mkdir -p "$CLUSTER_DIR"/{munge,state,spool}
  chmod 755 "$CLUSTER_DIR" "$CLUSTER_DIR/munge"
  dd if=/dev/urandom of="$CLUSTER_DIR/munge/key" bs=1024 count=1 status=none
  chmod 400 "$CLUSTER_DIR/munge/key"
  munged -f --socket="$CLUSTER_DIR/munge/sock" --key-file="$CLUSTER_DIR/munge/key" --pid-file="$CLUSTER_DIR/munge/pid" \
    --log-file="$CLUSTER_DIR/munge/log" --seed-file="$CLUSTER_DIR/munge/seed" ||
    { echo "SKIP: munged does not start: $(tail -3 "$CLUSTER_DIR/munge/log" 2>/dev/null)"; return 77; }
  local host cpus mem
  host=$(hostname -s)
  cpus=$(nproc)
  mem=$(( $(awk '/MemTotal/ {print $2}' /proc/meminfo) / 1024 / 2 ))
  cat > "$CLUSTER_DIR/slurm.conf" <<CONF
ClusterName=sphtest
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmctldPort=$(free_port)
SlurmdPort=$(free_port)
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$CLUSTER_DIR/munge/sock
StateSaveLocation=$CLUSTER_DIR/state
SlurmdSpoolDir=$CLUSTER_DIR/spool
SlurmctldPidFile=$CLUSTER_DIR/slurmctld.pid
SlurmdPidFile=$CLUSTER_DIR/slurmd.pid
SlurmctldLogFile=$CLUSTER_DIR/slurmctld.log
SlurmdLogFile=$CLUSTER_DIR/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
SlurmdTimeout=5
KillWait=5
MinJobAge=600
GresTypes=gpu
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem Gres=gpu:1 State=UNKNOWN
PartitionName=debug Nodes=$host Default=YES MaxTime=30 State=UP
CONF
  # A GPU in name only (no GPU here): GPU jobs are accepted and placed, and fail in the engine.
  echo "NodeName=$host Name=gpu File=/dev/null" > "$CLUSTER_DIR/gres.conf"
  export SLURM_CONF="$CLUSTER_DIR/slurm.conf"
  slurmctld -f "$SLURM_CONF" || { echo "SKIP: slurmctld does not start: $(tail -3 "$CLUSTER_DIR/slurmctld.log")"; return 77; }
  slurmd_start || return 77
}

slurmd_start() {
  slurmd -f "$SLURM_CONF" || { echo "SKIP: slurmd does not start: $(tail -3 "$CLUSTER_DIR/slurmd.log")"; return 77; }
  for _ in $(seq 100); do
    case "$(sinfo -h -o %T 2>/dev/null)" in idle|mixed|allocated) return 0 ;; esac
    sleep 0.2
  done
  echo "SKIP: the node did not come up: $(sinfo 2>&1 | tail -2); $(tail -3 "$CLUSTER_DIR/slurmctld.log")"
  return 77
}

slurmd_kill() {
  [ -f "$CLUSTER_DIR/slurmd.pid" ] && kill -9 "$(cat "$CLUSTER_DIR/slurmd.pid")" 2>/dev/null || true
  pkill -9 -f "slurmstepd.*$CLUSTER_DIR" 2>/dev/null || true
  pkill -9 -x slurmstepd 2>/dev/null || true
  pkill -9 -f -- "--worker $CLUSTER_JOBS" 2>/dev/null || true
}

cluster_stop() {
  [ -n "${CLUSTER_DIR:-}" ] || return 0
  slurmd_kill
  for p in slurmctld.pid munge/pid; do
    [ -f "$CLUSTER_DIR/$p" ] && kill "$(cat "$CLUSTER_DIR/$p")" 2>/dev/null || true
  done
  sleep 0.5
  for p in slurmctld.pid munge/pid; do
    [ -f "$CLUSTER_DIR/$p" ] && kill -9 "$(cat "$CLUSTER_DIR/$p")" 2>/dev/null || true
  done
  return 0
}
