#!/usr/bin/env bash
# A run that cannot write one of its frames (its name is taken by a directory, as a read-only
# or full target would refuse it): exit code 3 with a message naming the file, summary.json
# "failed", the frames before it complete, and no temporary file left.
# Usage: expect_write_failure.sh EXE OUT
set -u
exe=$1 out=$2
rm -rf "$out"
mkdir -p "$out/cavity_0002.vtu/blocked"
"$exe" cavity --re 100 --n 17 --solver march --max-time 3 --vtk-interval 1 --out "$out" >"$out.log" 2>"$out.err"
rc=$?
fail() { echo "expect_write_failure: $*"; cat "$out.err"; exit 1; }
[ "$rc" -eq 3 ] || fail "exit code $rc, expected 3"
grep -q "cannot write .*cavity_0002.vtu" "$out.err" || fail "no message naming the file"
grep -q '"status": "failed"' "$out/summary.json" || fail "summary.json does not say failed"
for f in $(sed -n 's/.*file="\([^"]*\)".*/\1/p' "$out/cavity.pvd"); do
  [ "$f" = cavity_0002.vtu ] && fail "the .pvd names the frame that was not written"
  tail -c 200 "$out/$f" | grep -q "</VTKFile>" || fail "frame $f is incomplete"
done
ls -A "$out" | grep -q '^\.tmp-' && fail "temporary files left"
echo "expect_write_failure: ok"
