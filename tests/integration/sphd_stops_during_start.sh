#!/usr/bin/env bash
# sphd stops on a SIGTERM that comes the moment it serves (systemd or Kubernetes stopping
# a daemon that has just started), with its HTTP gateway on. The daemon and two busy loops share
# one core at the lowest priority, so that its threads start late, as on a loaded machine: that
# is when a stop could come before the gateway's listening thread ran and leave it listening.
#   tests/integration/sphd_stops_during_start.sh SPHD WORK [RUNS]
set -euo pipefail
sphd="$1" work="$2" runs="${3:-30}"
source "$(dirname "$0")/../common/process.sh"
rm -rf "$work" && mkdir -p "$work"
core="$(taskset -pc $$ | sed 's/.*: //; s/[,-].*//')"
spinners=()
for _ in 1 2; do nice -n 19 taskset -c "$core" bash -c 'while :; do :; done' & spinners+=($!); done
trap 'kill "${spinners[@]}" 2>/dev/null || true' EXIT
hung=0
for i in $(seq "$runs"); do
  d="$work/run$i"
  mkdir -p "$d"
  nice -n 19 taskset -c "$core" "$sphd" --listen 127.0.0.1:0 --http-listen 127.0.0.1:0 --data-dir "$d/data" \
    --port-file "$d/port" --cpu-threads 1 > "$d/sphd.log" 2>&1 &
  pid=$!
  # Polled without a pause, so that the SIGTERM comes as soon as sphd serves (even a 1 ms sleep
  # lets the gateway's thread start first, and the test no longer finds the hang). How long a
  # start takes is not what is checked: on a loaded machine it can take many seconds, so the
  # wait lasts while sphd runs (ctest's timeout bounds a start that never ends).
  until [ -f "$d/port" ]; do kill -0 $pid 2>/dev/null || break; done
  [ -f "$d/port" ] || { echo "run $i: sphd exited before it served:"; cat "$d/sphd.log"; exit 1; }
  kill -TERM $pid
  # What is checked is that a stop is not lost (the hang waited for ever); 60 s tells a lost one
  # from a slow one even at nice 19 beside two busy loops.
  stopped_within 60 $pid || { hung=$((hung + 1)); echo "run $i: sphd still running 60 s after SIGTERM"; }
  rc=0; wait $pid || rc=$?
  [ $rc = 0 ] || [ $rc = 137 ] || { echo "run $i: sphd exited with $rc:"; cat "$d/sphd.log"; exit 1; }
done
[ $hung = 0 ] || { echo "$hung of $runs runs did not stop on SIGTERM"; exit 1; }
echo "sphd stopped after a SIGTERM in each of $runs starts"
