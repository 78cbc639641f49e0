#!/usr/bin/env bash
# Checkpoint/restart end to end for one case: a run killed with SIGKILL at a random moment after
# its first checkpoint and restarted with --restart ends with every frame and table byte-identical
# to an uninterrupted run (one thread); a run stopped by SIGTERM exits 143 with summary.json
# "interrupted", a final frame and a checkpoint, and its restart ends on the same last frame; a
# restart with a changed parameter exits 2 naming it.
# Usage: [THREADS=N] expect_restart.sh EXE OUT CHANGED_OPTION CASE ARGS...   (ARGS include --checkpoint-interval)
set -u
exe=$1 out=$2 changed=$3 case=$4
shift 4
args=("$@" --threads "${THREADS:-1}")  # THREADS: OpenMP threads of every run (default 1)
rm -rf "$out"
mkdir -p "$out"
fail() { echo "expect_restart $case: $*"; exit 1; }
last_frame() { ls "$1"/*.vtu | sort | tail -1; }

"$exe" "$case" "${args[@]}" --out "$out/full" >"$out/full.log" 2>&1 || fail "uninterrupted run failed: $(tail -3 "$out/full.log")"

# Starts a run into $out/$1 and waits (at most 120 s) for its first checkpoint; sets pid.
start_and_wait() {
  "$exe" "$case" "${args[@]}" --out "$out/$1" >"$out/$1.log" 2>&1 &
  pid=$!
  for _ in $(seq 1 1200); do
    [ -f "$out/$1/checkpoint.cbor" ] && break
    kill -0 "$pid" 2>/dev/null || break
    sleep 0.1
  done
}

# 1. SIGKILL at a random moment after the first checkpoint, then restart in place.
start_and_wait killed
sleep "0.$((RANDOM % 4))$((RANDOM % 10))"
kill -KILL "$pid" 2>/dev/null && killed=yes || killed="no (the run had ended)"
wait "$pid" 2>/dev/null
[ -f "$out/killed/checkpoint.cbor" ] || fail "no checkpoint was written"
"$exe" "$case" "${args[@]}" --out "$out/killed" --restart "$out/killed" >"$out/restart.log" 2>&1 ||
  fail "restart failed: $(tail -3 "$out/restart.log")"
grep -q "restarted from" "$out/restart.log" || fail "the restart did not say where it continued from"
grep -q '"status": "ok"' "$out/killed/summary.json" || fail "restarted summary.json is not ok"
n=0
for f in "$out/full"/*.vtu "$out/full"/*.csv; do
  cmp -s "$f" "$out/killed/$(basename "$f")" || fail "$(basename "$f") differs after kill -9 and restart"
  n=$((n + 1))
done
[ "$(ls "$out/killed"/*.vtu | wc -l)" -eq "$(ls "$out/full"/*.vtu | wc -l)" ] || fail "frame counts differ"
echo "expect_restart $case: killed: $killed; restarted at $(sed -n 's/.*restarted from .* at \(t = [^ ]*\).*/\1/p' "$out/restart.log"); $n files identical"

# 2. SIGTERM: clean stop with a final frame and checkpoint; the restart ends on the same frame.
start_and_wait term
kill -TERM "$pid" 2>/dev/null
wait "$pid"
rc=$?
if [ "$rc" -eq 143 ]; then
  grep -q '"status": "interrupted"' "$out/term/summary.json" || fail "SIGTERM: summary.json does not say interrupted"
  "$exe" "$case" "${args[@]}" --out "$out/term" --restart "$out/term" >"$out/term-restart.log" 2>&1 ||
    fail "restart after SIGTERM failed: $(tail -3 "$out/term-restart.log")"
  cmp -s "$(last_frame "$out/full")" "$(last_frame "$out/term")" || fail "SIGTERM + restart: the last frame differs"
  echo "expect_restart $case: SIGTERM exit 143, restarted, last frame identical"
else
  [ "$rc" -eq 0 ] || fail "SIGTERM: exit $rc, expected 143 (or 0 when the run had ended)"
fi

# 3. A restart with a different parameter is refused, naming it.
"$exe" "$case" "${args[@]}" $changed --out "$out/changed" --restart "$out/full" >"$out/changed.log" 2>&1
rc=$?
[ "$rc" -eq 2 ] || fail "restart with $changed: exit $rc, expected 2"
grep -q "differ from the checkpoint" "$out/changed.log" || fail "restart with $changed: $(cat "$out/changed.log")"
echo "expect_restart $case: restart with $changed refused: $(grep -o 'checkpoint.s: [^;]*' "$out/changed.log" | head -1)"
echo "expect_restart $case: ok"
