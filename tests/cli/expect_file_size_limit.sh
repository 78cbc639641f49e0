#!/usr/bin/env bash
# Runs under a file-size limit (ulimit -f, 1 KB blocks), started without mpirun: a run whose
# files fit starts and succeeds (MPI's start-up keeps no files of its own), and a run whose first
# frame does not fit fails with exit 3 saying "File too large", its summary.json "failed", and
# no temporary file left behind.
# Usage: expect_file_size_limit.sh EXE OUT
set -u
exe=$1 out=$2
rm -rf "$out"
mkdir -p "$out"
fail() { echo "expect_file_size_limit: $*"; exit 1; }

(ulimit -f 4000; "$exe" heat --n 11 --times 0.01 --out "$out/small" >"$out/small.log" 2>&1)
rc=$?
[ $rc -eq 0 ] || fail "a small run under ulimit -f 4000 exited $rc: $(tail -3 "$out/small.log")"
grep -q '"status": "ok"' "$out/small/summary.json" || fail "the small run's summary is not ok"

(ulimit -f 30; "$exe" heat --n 61 --times 0.01 --out "$out/big" >"$out/big.log" 2>&1)
rc=$?
[ $rc -eq 3 ] || fail "a frame beyond ulimit -f 30 exited $rc, not 3: $(tail -3 "$out/big.log")"
grep -q "File too large" "$out/big.log" || fail "the message does not say so: $(tail -3 "$out/big.log")"
grep -q '"status": "failed"' "$out/big/summary.json" ||
  fail "summary.json does not say failed: $(cat "$out/big/summary.json")"
if ls -A "$out/big" | grep -q '^\.tmp-'; then fail "a temporary file was left: $(ls -A "$out/big")"; fi
echo "expect_file_size_limit: ok"
