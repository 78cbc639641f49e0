#!/usr/bin/env bash
# A run stopped by SIGTERM: exit code 143, a message naming the signal, step and time,
# summary.json "running" while it runs and "interrupted" after, every frame the .pvd names present, no temporary file left.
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
fail() { echo "expect_interrupted: $*"; cat "$out.err"; exit 1; }
grep -q '"status": "running"' "$out/summary.json" || { kill -KILL "$pid"; fail "summary.json does not say running"; }
kill -TERM "$pid"
wait "$pid"
rc=$?
[ "$rc" -eq 143 ] || fail "exit code $rc, expected 143"
grep -q "interrupted by SIGTERM in the time loop at step [0-9]*, t = " "$out.err" || fail "no interruption message"
grep -q '"status": "interrupted"' "$out/summary.json" || fail "summary.json does not say interrupted"
for f in $(sed -n 's/.*file="\([^"]*\)".*/\1/p' "$out/heat.pvd"); do [ -s "$out/$f" ] || fail "frame $f missing"; done
ls -A "$out" | grep -q '^\.tmp-' && fail "temporary files left"
echo "expect_interrupted: ok"
