# Shell helpers for the tests that start sphd themselves: sourced, not run.

# stopped_within SECONDS PID: waits up to SECONDS for PID to exit; if it has not, kills it with
# SIGKILL and returns 1. The caller still reaps PID with `wait`.
stopped_within() {
  local seconds="$1" pid="$2"
  for _ in $(seq $((seconds * 20))); do kill -0 "$pid" 2>/dev/null || return 0; sleep 0.05; done
  kill -0 "$pid" 2>/dev/null || return 0
  kill -KILL "$pid"
  return 1
}

# served FILE PID: waits until FILE (a port file) is written or PID exits; returns 1 if it
# exited first. How long a start takes is not what the tests check, and on a loaded machine it
# can take many seconds: the wait lasts while the daemon runs, at most 300 s.
served() {
  local file="$1" pid="$2"
  for _ in $(seq 3000); do
    [ -s "$file" ] && return 0
    kill -0 "$pid" 2>/dev/null || { [ -s "$file" ]; return; }
    sleep 0.1
  done
  return 1
}
