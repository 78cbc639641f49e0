#!/usr/bin/env bash
# The adaptive fronts stay within the machine's memory and honour SIGTERM wherever they are:
#  1. a runaway refinement (--threshold 1e-300 --max-levels 8) under a 1.5 GB address-space
#     limit stops before the level that would not fit: exit 3, "adaptation stopped" naming the
#     node counts, summary.json "failed" with that error;
#  2. the same runaway stopped by SIGTERM ends within 3 s with exit 143 and "interrupted";
#  3. burgers3d-adaptive with an adaptation pass every few steps (most of its time): SIGTERM at
#     staggered shares of its uninterrupted run's time until one lands inside an adaptation pass (stencils, weights, CGAL), exit
#     143 within 3 s, a checkpoint; its restart ends with the uninterrupted run's errors.csv and
#     node_count.csv byte for byte.
# Usage: expect_adaptive_bounds.sh EXE OUT
set -u
exe=$1 out=$2
fail() { echo "expect_adaptive_bounds: $*"; exit 1; }
rm -rf "$out"
mkdir -p "$out"
runaway=(burgers2d-adaptive --n0 9 --times 0.05 --threshold 1e-300 --max-levels 8 --no-vtk)
(ulimit -v 1500000; timeout 120 "$exe" "${runaway[@]}" --out "$out/capped" >/dev/null 2>"$out/capped.err")
rc=$?
[ "$rc" -eq 3 ] || fail "capped runaway: exit $rc, expected 3: $(tail -2 "$out/capped.err")"
grep -q "adaptation stopped: refining would take the node set from [0-9]* to [0-9]* nodes, beyond its bound" \
  "$out/capped.err" || fail "capped runaway: $(tail -2 "$out/capped.err")"
/usr/bin/python3 - "$out/capped/summary.json" <<'P' || fail "capped runaway: summary.json"
import json, sys
s = json.load(open(sys.argv[1]))
assert s["status"] == "failed" and "adaptation stopped" in s["error"], (s["status"], s.get("error"))
P
echo "expect_adaptive_bounds: capped: $(grep -o 'from [0-9]* to [0-9]* nodes, beyond its bound of [0-9]*' "$out/capped.err")"

stop_within() {  # stop_within PID SECONDS: SIGTERM now; rc = its exit code if it ends within SECONDS
  local pid=$1 limit=$2 start
  start=$(date +%s%N)
  kill -TERM "$pid"
  while kill -0 "$pid" 2>/dev/null; do
    if [ $((($(date +%s%N) - start) / 1000000)) -gt $((limit * 1000)) ]; then
      kill -KILL "$pid"
      wait "$pid"
      rc=timeout
      return
    fi
    sleep 0.05
  done
  wait "$pid"
  rc=$?
}
"$exe" "${runaway[@]}" --out "$out/term" >/dev/null 2>"$out/term.err" &
pid=$!
sleep 3
stop_within "$pid" 3
[ "$rc" = 143 ] || fail "runaway after SIGTERM: $rc (expected 143 within 3 s): $(tail -1 "$out/term.err")"
grep -q '"status": "interrupted"' "$out/term/summary.json" || fail "runaway: summary.json not interrupted"
echo "expect_adaptive_bounds: runaway stopped: $(tail -1 "$out/term.err")"

# RBF-FD of degree 4: its stencil search and weights take most of each pass (with degree 3 the
# step limit's power iteration does, and most signals landed there).
front=(burgers3d-adaptive --n0 17 --max-levels 2 --times 0.005,0.01 --adapt-interval 0.0005 --no-vtk --threads 1
  --method rbf-fd --rbf-fd-degree 4)
start=$(date +%s%N)
"$exe" "${front[@]}" --out "$out/ref" >/dev/null 2>"$out/ref.err" || fail "reference run: $(cat "$out/ref.err")"
ref_ms=$((($(date +%s%N) - start) / 1000000))  # the signals at shares of it: as slow as the machine
hit=""
for share in 75 80 70 85 65 90 60 72 78 82 68 88; do  # after the initial refinement (2/3 of it)
  wait_s=$(awk -v ms="$ref_ms" -v p="$share" 'BEGIN { printf "%.2f", ms * p / 100000 }')
  d="$out/cut.$wait_s"
  "$exe" "${front[@]}" --out "$d" >/dev/null 2>"$d.err" &
  pid=$!
  sleep "$wait_s"
  stop_within "$pid" 3
  [ "$rc" = 0 ] && continue  # it finished first
  [ "$rc" = 143 ] || fail "SIGTERM at $wait_s s: $rc (expected 143 within 3 s): $(tail -1 "$d.err")"
  grep -q "in the initial refinement" "$d.err" && continue  # before the first step
  grep -q "interrupted by SIGTERM in the \(adaptation\|stencil search\|weights' assembly\)" "$d.err" || continue
  [ -s "$d/checkpoint.cbor" ] || fail "SIGTERM at $wait_s s in an adaptation pass left no checkpoint"
  "$exe" "${front[@]}" --restart "$d" --out "$d" >/dev/null 2>"$d.restart.err" ||
    fail "restart after SIGTERM at $wait_s s: $(tail -2 "$d.restart.err")"
  for f in errors.csv node_count.csv; do
    cmp -s "$out/ref/$f" "$d/$f" || fail "$f after the restart from $wait_s s differs from the uninterrupted run's"
  done
  hit="$wait_s s: $(tail -1 "$d.err")"
  break
done
[ -n "$hit" ] || fail "no SIGTERM landed inside an adaptation pass"
echo "expect_adaptive_bounds: SIGTERM at $hit; the restart equals the uninterrupted run"
