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
