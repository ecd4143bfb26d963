#!/usr/bin/env bash
# The settings deploy/kubernetes/sphd.yaml gives sphd (its ConfigMap) are ones sphd starts with:
# with SPHD_TOKEN, as the StatefulSet sets it, it serves; without, it refuses the pod's
# addresses. Ports 0 and a scratch data folder stand in for the pod's.
#   tests/deploy/kubernetes_settings.sh SPHD NODE WORK
set -euo pipefail
sphd="$1" node="$2" work="$3"
here="$(cd "$(dirname "$0")/../.." && pwd)"
source "$here/tests/common/process.sh"
rm -rf "$work" && mkdir -p "$work"
NODE_PATH="$here/tools/node_modules" "$node" -e "
const { parseAllDocuments } = require('yaml');
const docs = parseAllDocuments(require('fs').readFileSync('$here/deploy/kubernetes/sphd.yaml', 'utf8')).map((d) => d.toJS());
require('fs').writeFileSync('$work/sphd.yaml', docs.find((d) => d.kind === 'ConfigMap').data['sphd.yaml']);"
grep -q "listen: 0.0.0.0" "$work/sphd.yaml" || { echo "the ConfigMap's settings do not listen on the pod's addresses"; exit 1; }
# Without a token: refused at once, naming the rule.
if "$sphd" --config "$work/sphd.yaml" --data-dir "$work/data" --listen 0.0.0.0:0 --http-listen 0.0.0.0:0 > "$work/no_token.out" 2>&1; then
  echo "sphd served the pod's addresses without a token"; exit 1
fi
grep -q "no token is set" "$work/no_token.out" || { echo "unexpected refusal: $(cat "$work/no_token.out")"; exit 1; }
# With one: it serves.
SPHD_TOKEN="k8s-test-token-0123456789" "$sphd" --config "$work/sphd.yaml" --data-dir "$work/data" --listen 0.0.0.0:0 \
  --http-listen 0.0.0.0:0 --port-file "$work/port" > "$work/sphd.log" 2>&1 &
pid=$!
served "$work/port" $pid || { echo "sphd did not start with the ConfigMap's settings:"; cat "$work/sphd.log"; exit 1; }
kill -TERM $pid
stopped_within 60 $pid || { echo "sphd did not stop within 60 s of SIGTERM:"; cat "$work/sphd.log"; exit 1; }
wait $pid || { echo "sphd stopped with an error:"; cat "$work/sphd.log"; exit 1; }
echo "kubernetes settings: sphd starts with them (and SPHD_TOKEN), refuses them without"
