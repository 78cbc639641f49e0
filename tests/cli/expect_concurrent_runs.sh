#!/usr/bin/env bash
# Serial runs side by side (as a user's scripts or ctest -j start them): 48 short heat runs with
# checkpoints (MPI-IO), started 30 ms apart so that runs begin while others end, all succeed.
# Open MPI's isolated singletons shared one session directory that the first to end removed, so
# a neighbour failed in MPI_Init ("unable to create the desired directory") or in MPI_File_open.
# Usage: expect_concurrent_runs.sh EXE OUT
set -u
exe=$1 out=$2
rm -rf "$out"
mkdir -p "$out"
fail() { echo "expect_concurrent_runs: $*"; exit 1; }
pids=()
for k in $(seq 1 48); do
  "$exe" heat --n 9 --times 0.002,0.004 --checkpoint-interval 0.001 --no-vtk --threads 1 \
    --out "$out/r$k" >"$out/r$k.log" 2>&1 &
  pids+=($!)
  sleep 0.03
done
failed=0
for k in "${!pids[@]}"; do
  if ! wait "${pids[$k]}"; then
    failed=$((failed + 1))
    echo "run $((k + 1)): $(grep -v '^ *$' "$out/r$((k + 1)).log" | head -2)"
  fi
done
[ "$failed" -eq 0 ] || fail "$failed of 48 runs failed"
echo "expect_concurrent_runs: 48 runs started 30 ms apart, all ok"
