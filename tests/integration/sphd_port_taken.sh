#!/usr/bin/env bash
# A port that one sphd serves is refused to a second: gRPC and cpp-httplib both default to
# SO_REUSEPORT, with which the second daemon started and the kernel split the clients (their
# tokens and cases) between the two. The second must exit at once, naming the address and port.
#   tests/integration/sphd_port_taken.sh SPHD WORK
set -euo pipefail
sphd="$1" work="$2"
source "$(dirname "$0")/../common/process.sh"
rm -rf "$work" && mkdir -p "$work"
"$sphd" --listen 127.0.0.1:0 --http-listen 127.0.0.1:0 --data-dir "$work/first" --port-file "$work/port" \
  --http-port-file "$work/http_port" --cpu-threads 1 > "$work/first.log" 2>&1 &
first=$!
trap 'kill -TERM $first 2>/dev/null || true' EXIT
served "$work/port" $first || { echo "the first sphd did not start:"; cat "$work/first.log"; exit 1; }
grpc_port="$(cat "$work/port")" http_port="$(cat "$work/http_port")"

second() {  # $1: a name; the rest: sphd's listening options. It must refuse to start.
  local name="$1"; shift
  "$sphd" "$@" --data-dir "$work/$name" --cpu-threads 1 > "$work/$name.log" 2>&1 &
  local pid=$!
  stopped_within 30 $pid || { echo "$name: a second sphd started on a served port:"; cat "$work/$name.log"; exit 1; }
  local rc=0; wait $pid || rc=$?
  [ $rc != 0 ] || { echo "$name: exited 0"; cat "$work/$name.log"; exit 1; }
  cat "$work/$name.log"
}
second grpc --listen "127.0.0.1:$grpc_port" --http-listen ""
grep -q "listen: cannot serve gRPC on 127.0.0.1:$grpc_port: port $grpc_port on 127.0.0.1 is already served" "$work/grpc.log" \
  || { echo "grpc: the refusal does not name the address and port"; exit 1; }
second http --listen 127.0.0.1:0 --http-listen "127.0.0.1:$http_port"
grep -q "http_listen: cannot serve HTTP on 127.0.0.1:$http_port: port $http_port on 127.0.0.1 is already served" "$work/http.log" \
  || { echo "http: the refusal does not name the address and port"; exit 1; }
kill -0 $first || { echo "the first sphd is gone:"; cat "$work/first.log"; exit 1; }
echo "a second sphd on gRPC port $grpc_port and on HTTP port $http_port refused to start; the first still serves"
