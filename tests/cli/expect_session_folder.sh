#!/usr/bin/env bash
# A run started without mpirun keeps MPI's session directory in a folder of its own under
# TMPDIR, and nothing of it is left however the run ends: a normal end, a SIGTERM to its process
# group inside MPI's start-up or inside the run, a kill -9 of the run alone; 12 runs side by side
# share no folder. With an unusable TMPDIR (a file) MPI cannot start: exit 1 and one line that
# says why.
# Usage: expect_session_folder.sh EXE OUT
set -u
exe=$1 out=$2
rm -rf "$out"
mkdir -p "$out/tmp"
fail() { echo "expect_session_folder: $*"; exit 1; }
export TMPDIR=$out/tmp
empty_soon() {  # empty_soon WHAT: TMPDIR empty within 2 s (the watcher ends just after the run)
  for _ in $(seq 40); do [ -z "$(ls -A "$TMPDIR")" ] && return; sleep 0.05; done
  fail "$1 left $(ls -A "$TMPDIR")"
}
run=(heat --n 11 --times 0.01 --threads 1 --no-vtk)

"$exe" "${run[@]}" --out "$out/ok" >/dev/null 2>"$out/ok.err" || fail "a plain run: $(cat "$out/ok.err")"
empty_soon "a run that ended normally"

# A long run, seen with its folder while it runs, then SIGTERM (to the group) or kill -9 (to
# the run alone).
long=(heat --n 61 --times 5 --threads 1 --no-vtk)
for how in TERM KILL; do
  setsid "$exe" "${long[@]}" --out "$out/long.$how" >/dev/null 2>"$out/long.$how.err" &
  pid=$!
  for _ in $(seq 100); do [ -s "$out/long.$how/summary.json" ] && break; sleep 0.05; done
  ls -d "$TMPDIR"/meshfree-mpi-* >/dev/null 2>&1 || fail "no session folder while the run runs"
  if [ "$how" = TERM ]; then kill -TERM -- "-$pid"; else kill -KILL "$pid"; fi
  wait "$pid"
  rc=$?
  [ "$how" = KILL ] || [ "$rc" -eq 143 ] || fail "SIGTERM in the run: exit $rc"
  empty_soon "a run stopped by SIG$how"
done

# SIGTERM to the group at delays around MPI's start-up (before, inside, just after).
for delay in 0.1 0.15 0.2 0.25 0.3; do
  setsid "$exe" "${run[@]}" --out "$out/start.$delay" >/dev/null 2>&1 &
  pid=$!
  sleep "$delay"
  kill -TERM -- "-$pid" 2>/dev/null
  wait "$pid"
  empty_soon "a SIGTERM $delay s into a run"
done

# Runs side by side: each its own folder, all gone at the end.
pids=()
for k in $(seq 12); do
  "$exe" "${run[@]}" --out "$out/side.$k" >/dev/null 2>"$out/side.$k.err" &
  pids+=($!)
done
for k in "${!pids[@]}"; do
  wait "${pids[k]}" || fail "run $((k + 1)) of 12 side by side: $(cat "$out/side.$((k + 1)).err")"
done
empty_soon "12 runs side by side"

# TMPDIR a file: MPI cannot start.
touch "$out/not_a_folder"
TMPDIR=$out/not_a_folder "$exe" "${run[@]}" --out "$out/no_tmp" >/dev/null 2>"$out/no_tmp.err"
rc=$?
for _ in $(seq 40); do [ -s "$out/no_tmp.err" ] && break; sleep 0.05; done
sleep 0.1
[ "$rc" -eq 1 ] && [ "$(wc -l <"$out/no_tmp.err")" -eq 1 ] &&
  grep -q '^meshfree: MPI could not start (exit 1): Open MPI says ".*mkdir' "$out/no_tmp.err" ||
  fail "an unusable TMPDIR: exit $rc: $(cat "$out/no_tmp.err")"
echo "expect_session_folder: ok"
