#!/usr/bin/env bash
# sphctl as a user runs it: a short case end to end, a bad case refused with exit code 2 and the
# field named, a guard stop with exit code 1, --json output, and the files ParaView opens.
#   sphctl_local_run.sh SPHCTL CASES_DIR WORK_DIR
set -euo pipefail
# Output is matched as `grep -q P <<< "$out"`, never `echo "$out" | grep -q P`: grep -q exits at
# its first match, and an echo still writing then dies of SIGPIPE, which pipefail makes a failure.
sphctl="$1"; cases="$2"; work="$3"
rm -rf "$work"; mkdir -p "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }

# 1. A short run completes, writes the three files, and says where the ParaView file is.
out=$("$sphctl" run --local "$cases/demo.yaml" --out "$work/demo" --set time.end_time=0.02 --set time.output_interval=0.01 --device cpu)
grep -q "^status: completed" <<< "$out" || fail "demo did not complete: $out"
grep -q "ParaView: open .*/frames.xdmf" <<< "$out" || fail "no ParaView line"
for f in frames.h5 frames.xdmf summary.json; do [ -s "$work/demo/$f" ] || fail "missing $f"; done
grep -q '"status": "completed"' "$work/demo/summary.json" || fail "summary status"
grep -q '"particle_steps_per_s"' "$work/demo/summary.json" || fail "summary keys"
grep -c "<Grid Name=\"step" "$work/demo/frames.xdmf" | grep -qx 3 || fail "expected 3 frames in the XDMF"
grep -q "^progress " <<< "$out" || fail "no plain progress lines off a terminal"

# 2. --json prints the summary on stdout.
"$sphctl" run --local "$cases/demo.yaml" --out "$work/json" --set time.end_time=0.005 --json > "$work/json.out"
grep -q '"status": "completed"' "$work/json.out" || fail "--json summary"

# 3. A bad case: exit 2, the field's path and reason, nothing written.
cat > "$work/bad.yaml" <<'YAML'
dimensions: 2
particle_spacing: 0.02
fluid: { density: -1, viscosity: { artificial: { alpha: 0.1 } } }
gravity: { y: -9.81 }
fluid_blocks: [ { box: { min: { x: 0, y: 0.5 }, max: { x: 1, y: 0 } } } ]
time: { end_time: 1 }
YAML
set +e
err=$("$sphctl" run --local "$work/bad.yaml" --out "$work/bad" 2>&1); rc=$?
set -e
[ $rc -eq 2 ] || fail "bad case exit code $rc"
grep -q "fluid.density = -1: must be > 0" <<< "$err" || fail "density error not named: $err"
grep -q "fluid_blocks\[0\].box.max.y = 0: must exceed min.y = 0.5" <<< "$err" || fail "box error not named: $err"
[ ! -e "$work/bad" ] || fail "a refused case wrote output"

# 4. The guard: a sound speed far too low stops the run with exit 1 and names the limit.
set +e
"$sphctl" run --local "$cases/demo.yaml" --out "$work/guard" --set fluid.sound_speed=2 \
  --set fluid_blocks[0].hydrostatic=false --set time.end_time=0.5 > "$work/guard.out" 2>&1; rc=$?
set -e
[ $rc -eq 1 ] || fail "guard exit code $rc"
grep -q "stopped by: density_error" "$work/guard.out" || fail "guard limit not reported"
grep -q '"limit": "density_error"' "$work/guard/summary.json" || fail "guard not in summary"
! grep -qi nan "$work/guard/summary.json" || fail "NaN in the summary"

# 5. Ctrl-C stops a run cleanly: exit 1, status cancelled, the summary and frames kept.
"$sphctl" run --local "$cases/demo.yaml" --out "$work/cancel" --threads 1 > "$work/cancel.out" 2>&1 &
pid=$!
for _ in $(seq 50); do [ -s "$work/cancel/frames.xdmf" ] && break; sleep 0.1; done
sleep 0.5
kill -INT $pid
set +e
wait $pid; rc=$?
set -e
[ $rc -eq 1 ] || fail "cancel exit code $rc"
grep -q '"status": "cancelled"' "$work/cancel/summary.json" || fail "cancelled run has no summary"
grep -q "<Grid Name=\"step" "$work/cancel/frames.xdmf" || fail "cancelled run lost its frames"

# 6. A cancelled run with checkpoints resumes to the end.
"$sphctl" run --local "$cases/demo.yaml" --out "$work/resume" --threads 1 --checkpoint-every 0.2 \
  --set time.end_time=0.3 > /dev/null 2>&1 &
pid=$!
for _ in $(seq 100); do [ -s "$work/resume/checkpoint.h5" ] && break; sleep 0.1; done
sleep 0.3
kill -INT $pid; wait $pid || true
[ -s "$work/resume/checkpoint.h5" ] || fail "no checkpoint written"
out=$("$sphctl" run --local "$cases/demo.yaml" --out "$work/resume" --resume --set time.end_time=0.3)
grep -q "^resumed from: t = " <<< "$out" || fail "did not resume: $out"
grep -q "^status: completed" <<< "$out" || fail "resumed run did not complete"

# 7. validate.
grep -q "valid" <<< "$("$sphctl" validate "$cases/couette_2d.yaml")" || fail "validate"
echo "1 passed, 0 failed"
