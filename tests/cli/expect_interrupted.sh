#!/usr/bin/env bash
# A run stopped by SIGTERM: exit code 3, a message naming the signal, step and time,
# summary.json "failed", every frame the .pvd names present, no temporary file left.
# Usage: expect_interrupted.sh EXE OUT
set -u
exe=$1 out=$2
rm -rf "$out"
"$exe" heat --n 41 --method rbf-fd --times 0.001,10 --out "$out" >"$out.log" 2>"$out.err" &
pid=$!
for _ in $(seq 1 100); do  # until the first frame after t = 0 is written (at most 10 s)
  [ -f "$out/heat_0001.vtu" ] && break
  sleep 0.1
done
kill -TERM "$pid"
wait "$pid"
rc=$?
fail() { echo "expect_interrupted: $*"; cat "$out.err"; exit 1; }
[ "$rc" -eq 3 ] || fail "exit code $rc, expected 3"
grep -q "interrupted by SIGTERM in the time loop at step [0-9]*, t = " "$out.err" || fail "no interruption message"
grep -q '"status": "failed"' "$out/summary.json" || fail "summary.json does not say failed"
for f in $(sed -n 's/.*file="\([^"]*\)".*/\1/p' "$out/heat.pvd"); do [ -s "$out/$f" ] || fail "frame $f missing"; done
ls -A "$out" | grep -q '^\.tmp-' && fail "temporary files left"
echo "expect_interrupted: ok"
