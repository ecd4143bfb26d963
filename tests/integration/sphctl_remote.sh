#!/usr/bin/env bash
# sphctl against a real sphd, as a user drives it: submit and watch, list, show, fetch (and open
# the files), a sweep file, cancel, the exit codes of a bad case, an unknown job, a daemon that
# is not there, and a missing token.
#   sphctl_remote.sh SPHCTL SPHD CASES_DIR WORK_DIR
set -euo pipefail
source "$(dirname "$0")/../common/process.sh"
# Output is matched as `grep -q P <<< "$out"`, never `echo "$out" | grep -q P`: grep -q exits at
# its first match, and an echo still writing then dies of SIGPIPE, which pipefail makes a failure.
sphctl="$1"; sphd="$2"; cases="$3"; work="$4"
rm -rf "$work"; mkdir -p "$work"
fail() { echo "FAIL: $*" >&2; [ -f "$work/sphd.log" ] && tail -20 "$work/sphd.log" >&2; exit 1; }

port=$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
export SPH_SERVER="127.0.0.1:$port"
start_daemon() {
  rm -f "$work/port"
  "$sphd" --listen "$SPH_SERVER" --data-dir "$work/data" --port-file "$work/port" --http-listen "" --cpu-threads 1 "$@" \
    >> "$work/sphd.log" 2>&1 &
  daemon=$!
  served "$work/port" "$daemon" && return
  fail "sphd did not start"
}
stop_daemon() { kill -TERM "$daemon"; wait "$daemon" || fail "sphd exit status $?"; }

# 0. No daemon yet: exit code 4, and the message says where it looked.
set +e
out=$("$sphctl" list 2>&1); rc=$?
set -e
[ $rc -eq 4 ] || fail "no daemon: expected exit 4, got $rc: $out"
grep -q "cannot reach sphd at 127.0.0.1:$port" <<< "$out" || fail "no daemon message: $out"

start_daemon
trap 'kill -9 $daemon 2>/dev/null || true' EXIT

# 1. submit --watch: progress lines off a terminal, the result, exit 0.
out=$("$sphctl" submit "$cases/demo.yaml" --set particle_spacing=0.04 --set time.end_time=0.1 --watch)
grep -q "^progress " <<< "$out" || fail "no progress lines: $out"
grep -q ": completed$" <<< "$out" || fail "not completed: $out"
job=$(echo "$out" | sed -n 's/^job \(j[0-9a-f]*\) queued.*/\1/p')
[ -n "$job" ] || fail "no job id in: $out"

# 2. list and show know it; --json parses.
grep -q "^$job *completed" <<< "$("$sphctl" list)" || fail "list"
grep -q "particles:" <<< "$("$sphctl" show "$job")" || fail "show"
"$sphctl" show "$job" --json | python3 -c 'import json,sys; j=json.load(sys.stdin); assert j["state"]=="JOB_STATE_COMPLETED", j; assert isinstance(j["result"]["particles"], int), j["result"]["particles"]'

# 3. fetch: the files land and ParaView's file is named; the HDF5 opens.
out=$("$sphctl" fetch "$job" -o "$work/fetched")
grep -q "ParaView: open .*/frames.xdmf" <<< "$out" || fail "fetch: $out"
for f in frames.h5 frames.xdmf summary.json job.log; do [ -s "$work/fetched/$f" ] || fail "missing $f"; done
cmp "$work/fetched/summary.json" "$work/data/jobs/$job/summary.json" || fail "summary differs"
if command -v h5ls > /dev/null; then grep -q . <<< "$(h5ls "$work/fetched/frames.h5")" || fail "h5ls"; fi

# 4. run (no --local) goes through the daemon and fetches into --out.
out=$("$sphctl" run "$cases/demo.yaml" --set particle_spacing=0.05 --set time.end_time=0.02 --out "$work/run")
[ -s "$work/run/frames.xdmf" ] || fail "run --out did not fetch: $out"

# 5. A sweep file: two points, watched to the end.
cat > "$work/sweep.yaml" <<YAML
case: $cases/demo.yaml
label: speeds
grid:
  particle_spacing: [0.05]
  time.end_time: [0.01, 0.02]
YAML
out=$("$sphctl" sweep "$work/sweep.yaml" --watch) || fail "sweep exit $?: $out"
grep -q "2 completed, 0 failed or cancelled, of 2" <<< "$out" || fail "sweep: $out"
[ "$("$sphctl" list --state completed | grep -c speeds)" -eq 2 ] || fail "list --state of the sweep"

# 6. A bad case: exit 2 with the field named, nothing queued.
n_before=$("$sphctl" list --json | python3 -c 'import json,sys; print(len(json.load(sys.stdin).get("jobs",[])))')
set +e
out=$("$sphctl" submit "$cases/demo.yaml" --set particle_spacing=-1 2>&1); rc=$?
set -e
[ $rc -eq 2 ] || fail "bad case: expected exit 2, got $rc"
grep -q "particle_spacing" <<< "$out" || fail "bad case message: $out"
n_after=$("$sphctl" list --json | python3 -c 'import json,sys; print(len(json.load(sys.stdin).get("jobs",[])))')
[ "$n_before" = "$n_after" ] || fail "a bad case was queued"

# 7. cancel a running job: exit 0, then its watch ends with exit 1 (cancelled).
long=$("$sphctl" submit "$cases/demo.yaml" --set particle_spacing=0.04 --set time.end_time=30)
for _ in $(seq 100); do "$sphctl" show "$long" | grep -q "running" && break; sleep 0.1; done
"$sphctl" cancel "$long" > /dev/null
set +e
"$sphctl" watch "$long" > "$work/watch_cancelled.out"; rc=$?
set -e
[ $rc -eq 1 ] || fail "watch of a cancelled job: expected exit 1, got $rc"
grep -q ": cancelled$" "$work/watch_cancelled.out" || fail "cancelled"

# 8. An unknown job: exit 5.
set +e
"$sphctl" show j0000000000 > /dev/null 2>&1; rc=$?
set -e
[ $rc -eq 5 ] || fail "unknown job: expected exit 5, got $rc"

# 9. A watch survives a daemon restart: it reconnects and ends with the job.
long=$("$sphctl" submit "$cases/demo.yaml" --set particle_spacing=0.04 --set time.end_time=0.6)
"$sphctl" watch "$long" > "$work/watch_restart.out" 2>&1 &
watcher=$!
for _ in $(seq 100); do "$sphctl" show "$long" | grep -q "running" && break; sleep 0.1; done
sleep 0.5
stop_daemon
sleep 1
start_daemon
wait $watcher || fail "watch across a restart: exit $? ($(tail -5 "$work/watch_restart.out"))"
grep -q "reconnected" "$work/watch_restart.out" || fail "no reconnect: $(cat "$work/watch_restart.out")"
grep -q ": completed$" "$work/watch_restart.out" || fail "not completed after restart"

# 10a. A flow-pattern map from a sweep of the duct (a short, coarse one): one labelled point per job.
duct=(--set particle_spacing=5e-4 --set domain.box.max.x=0.02 --set "fluid_blocks[0].box.max.x=0.02"
      --set "fluid_blocks[1].box.max.x=0.02" --set "containers[0].inner.max.x=0.02" --set time.end_time=0.01
      --set time.output_interval=0.005)
out=$("$sphctl" sweep "$cases/duct_periodic_2d.yaml" "${duct[@]}" --vary "fluid_blocks[1].velocity.x=0.085,0.65" \
      --vary "fluid_blocks[0].velocity.x=0.16,1.0" --watch) || fail "duct sweep: $out"
sweep=$(echo "$out" | sed -n 's/^sweep \(s[0-9a-f]*\): 4 jobs queued/\1/p')
[ -n "$sweep" ] || fail "no sweep id: $out"
"$sphctl" regime-map "$sweep" -o "$work/map" > "$work/map.out" || fail "regime-map: $(cat "$work/map.out")"
[ "$(grep -c stratified_smooth "$work/map/regime_map.csv")" -eq 4 ] || fail "map csv: $(cat "$work/map/regime_map.csv")"
head -1 "$work/map/regime_map.csv" | grep -q "^fluid_blocks\[1\].velocity.x,fluid_blocks\[0\].velocity.x,job,state,regime" \
  || fail "map csv header"
[ "$(grep -c "<circle cx" "$work/map/regime_map.svg")" -eq 5 ] || fail "map svg: 4 points and one legend entry"
grep -q ">oil velocity (m/s)</text>" "$work/map/regime_map.svg" || fail "map svg: the x axis takes the sweep's title of the field"
# Over a published map's lines: each drawn dashed and labelled, the map named in the legend; a bad
# file refused with the field and why, and no map written.
cat > "$work/reference.json" <<'JSON'
{"name": "a published map", "lines": [{"label": "ST / ST&MI", "points": [[0.05, 0.1], [0.5, 0.3], [1.0, 0.5]]},
                                      {"label": "to o/w", "points": [[0.05, 0.8], [1.0, 1.2]]}]}
JSON
"$sphctl" regime-map "$sweep" --reference "$work/reference.json" -o "$work/map_ref" > "$work/map_ref.out" \
  || fail "regime-map --reference: $(cat "$work/map_ref.out")"
[ "$(grep -c "<polyline" "$work/map_ref/regime_map.svg")" -eq 2 ] || fail "reference: two lines drawn"
grep -q ">ST / ST&amp;MI</text>" "$work/map_ref/regime_map.svg" || fail "reference: the line's label"
grep -q ">a published map</text>" "$work/map_ref/regime_map.svg" || fail "reference: its name in the legend"
echo '{"lines": [{"label": "x", "points": [[0.1, 0.2], [0.3]]}]}' > "$work/bad_reference.json"
set +e; out=$("$sphctl" regime-map "$sweep" --reference "$work/bad_reference.json" -o "$work/map_bad" 2>&1); rc=$?; set -e
[ $rc -eq 2 ] && grep -q "lines\[0\].points\[1\]" <<< "$out" || fail "bad reference: rc $rc, $out"
[ ! -e "$work/map_bad/regime_map.svg" ] || fail "bad reference: a map was written"
stop_daemon

# 10b. Every shipped sweep file reads, and its first point sets real fields: a daemon that takes
# at most one particle refuses it for its size alone (a bad file or field is refused before).
start_daemon --max-particles 1
for f in "$cases"/sweeps/*.yaml; do
  set +e; out=$("$sphctl" sweep "$f" 2>&1); rc=$?; set -e
  [ $rc -ne 0 ] || fail "sweep $f queued by a daemon of one particle"
  grep -q "points\[0\]: .*accepts at most 1" <<< "$out" || fail "shipped sweep $f: $out"
done
stop_daemon

# 10. A daemon with a token refuses a client without it (exit 5) and serves one with it.
echo "tok-$$" > "$work/token"
chmod 600 "$work/token"   # tokens are passwords: sphd refuses a file others can read
start_daemon --token-file "$work/token"
set +e
"$sphctl" list > /dev/null 2>&1; rc=$?
set -e
[ $rc -eq 5 ] || fail "no token: expected exit 5, got $rc"
SPH_TOKEN="tok-$$" "$sphctl" list > /dev/null || fail "with SPH_TOKEN"
"$sphctl" list --token-file "$work/token" > /dev/null || fail "with --token-file"
stop_daemon

# 11. The shipped settings file starts the daemon; a wrong key stops it with exit 2, named.
start_daemon --config "$cases/../deploy/sphd.yaml"
"$sphctl" list > /dev/null || fail "daemon from deploy/sphd.yaml"
stop_daemon
printf 'listen: 127.0.0.1:0\ncpu_thread: 2\n' > "$work/bad.yaml"
set +e
"$sphd" --config "$work/bad.yaml" --data-dir "$work/data" > "$work/bad.out" 2>&1; rc=$?
set -e
[ $rc -eq 2 ] || fail "bad settings: expected exit 2, got $rc"
grep -q "unknown setting 'cpu_thread'" "$work/bad.out" || fail "bad settings message: $(cat "$work/bad.out")"

# 12. TLS: a daemon with a certificate serves a client that trusts it, and not a plaintext one.
if command -v openssl > /dev/null; then
  openssl req -x509 -newkey rsa:2048 -nodes -days 1 -keyout "$work/key.pem" -out "$work/cert.pem" \
    -subj /CN=localhost -addext "subjectAltName=IP:127.0.0.1,DNS:localhost" > /dev/null 2>&1
  start_daemon --tls-cert "$work/cert.pem" --tls-key "$work/key.pem"
  "$sphctl" list --tls-ca "$work/cert.pem" > /dev/null || fail "TLS client"
  set +e
  out=$("$sphctl" list 2>&1); rc=$?
  set -e
  [ $rc -eq 4 ] || fail "plaintext client against a TLS daemon: expected exit 4, got $rc"
  grep -q "TLS" <<< "$out" || fail "plaintext client against a TLS daemon is not told of TLS: $out"
  stop_daemon
  # The HTTP port of a daemon with a certificate speaks HTTPS with it, and not plain HTTP.
  rm -f "$work/port" "$work/http_port"
  "$sphd" --listen 127.0.0.1:0 --data-dir "$work/data" --port-file "$work/port" --http-listen 127.0.0.1:0 \
    --http-port-file "$work/http_port" --cpu-threads 1 --tls-cert "$work/cert.pem" --tls-key "$work/key.pem" >> "$work/sphd.log" 2>&1 &
  daemon=$!
  served "$work/port" "$daemon" || fail "sphd did not start with TLS"
  https="https://127.0.0.1:$(cat "$work/http_port")"
  curl -sf --cacert "$work/cert.pem" "$https/dashboard.json" | grep -q tokenRequired || fail "HTTPS on the HTTP port"
  curl -sf --cacert "$work/cert.pem" "$https/api/v1/jobs" > /dev/null || fail "the API over HTTPS"
  if curl -sf --max-time 5 "http://127.0.0.1:$(cat "$work/http_port")/dashboard.json" > /dev/null 2>&1; then
    fail "plain HTTP answered on a TLS daemon's HTTP port"
  fi
  stop_daemon
  # A key file that is not a key: refused at start, naming the setting (not "address in use").
  echo "not a key" > "$work/garbage.pem"
  set +e
  "$sphd" --listen 127.0.0.1:0 --data-dir "$work/data" --http-listen "" --tls-cert "$work/cert.pem" --tls-key "$work/garbage.pem" \
    > "$work/tls.out" 2>&1; rc=$?
  set -e
  [ $rc -ne 0 ] || fail "a garbage TLS key was accepted"
  grep -q "tls_key: .* is not a PEM private key" "$work/tls.out" || fail "garbage TLS key message: $(cat "$work/tls.out")"
else
  echo "sphctl remote: no openssl here, TLS not checked"
fi
trap - EXIT
echo "sphctl remote: all checks passed"
