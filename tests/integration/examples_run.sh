#!/usr/bin/env bash
# Every example case (cases/examples/) validates, builds its scene and runs its first steps on
# one thread (`time.max_steps=25`): an example that stops working fails here, not in a user's hands.
#   examples_run.sh SPHCTL CASES_DIR WORK_DIR
set -euo pipefail
sphctl="$1"; cases="$2"; work="$3"
rm -rf "$work"; mkdir -p "$work"
n=0
for f in "$cases"/examples/*.yaml; do
  name=$(basename "$f" .yaml)
  if ! "$sphctl" run --local "$f" --set time.max_steps=25 --threads 1 --device cpu --out "$work/$name" --json \
      > "$work/$name.json" 2> "$work/$name.err"; then
    echo "examples_run: $name failed:"; cat "$work/$name.err" "$work/$name.json"; exit 1
  fi
  grep -q '"status": "completed"' "$work/$name.json" || { echo "examples_run: $name did not complete"; exit 1; }
  n=$((n + 1))
done
[ "$n" -ge 8 ] || { echo "examples_run: only $n examples"; exit 1; }
echo "examples_run: $n examples validated, built and stepped"
