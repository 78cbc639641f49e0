#!/usr/bin/env bash
# The steady cases solved by Newton on 2 and 3 processes: one distributed system
# whose Jacobian is an MPIAIJ matrix factorised by MUMPS. The lid-driven cavity at Re 1000 on
# 33^2 with GSPH-W3 (its default) and RBF-FD, and natural convection at Ra 1e5 on 33^2 with
# RBF-FD and GSPH-W3: every field at every node, the centreline (and Nusselt) profiles and the
# deviations from the published tables equal the 1-process run's to 1e-10 (relative); so does
# a grid sequence 21^2 -> 41^2 (the coarse state moved across processes); summary.json records
# the processes; the progress is printed once. The cavity's and natconv's marches run
# distributed too, the cavity's with and without its steady-state extrapolation (its
# checkpoints restart on another process count, the extrapolation's snapshots too).
# Usage: expect_distributed_steady.sh EXE OUT
set -u
exe=$1 out=$2
fail() { echo "expect_distributed_steady: $*"; exit 1; }
. "$(dirname "$0")/distributed_helpers.sh"
same_run() {  # same_run CASE A B: fields, profiles and published deviations of runs A and B agree
  local name=$1 a=$2 b=$3 f csv
  local names=(u v p vorticity) profiles=(centerline_u.csv centerline_v.csv)
  [ "$name" = natconv ] && names=(u v p T) profiles=(centerline_u.csv centerline_v.csv nusselt.csv table1.csv)
  for f in "${names[@]}"; do fields "$a/${name}_0000.vtu" "$b/${name}_0000.pvtu" "$f"; done
  # natconv's velocities reach ~70 (unit alpha/L): its profiles are compared relative to at
  # least that unit (1.4 % of the largest), where the centre's small values (u = 0.011 at y = 0.5)
  # would otherwise count as 1e-4.
  local floor=1e-4
  [ "$name" = natconv ] && floor=1
  for csv in "${profiles[@]}"; do compare "$a" "$b" "$csv" 1e-10 "$floor"; done
  /usr/bin/python3 - "$a/summary.json" "$b/summary.json" <<'P' || fail "the summaries of $a and $b disagree"
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:])
p = b["processes"]
assert a["status"] == b["status"] == "ok", (a["status"], b["status"])
assert sum(p["owned_nodes"]) == b["parameters"]["nodes"] == a["parameters"]["nodes"], p
assert len(p["owned_nodes"]) == p["count"] > 1 and all(h > 0 for h in p["halo_nodes"]), p
published = lambda s: s["metrics"].get("deviation", s["metrics"].get("published", []))
for da, db in zip(published(a), published(b)):
    for k, x in da.items():
        if isinstance(x, float):
            assert abs(x - db[k]) <= 1e-10 * abs(x), (k, x, db[k])
print("published deviations", [{k: x for k, x in d.items() if k.startswith(("max_abs", "rel_dev"))} for d in published(b)],
      "Newton steps", a["metrics"]["newton"]["newton_iterations"], b["metrics"]["newton"]["newton_iterations"],
      "processes", p["owned_nodes"], p["halo_nodes"])
P
}
for method in gsph rbf-fd; do
  args=(cavity --n 33 --re 1000 --method "$method" --threads 1)
  "$exe" "${args[@]}" --out "$out/$method.1" >/dev/null 2>"$out/err" || fail "$method on 1 process: $(cat "$out/err")"
  mpi 2 "$exe" "${args[@]}" --out "$out/$method.2" >"$out/log" 2>"$out/err" || fail "$method on 2 processes: $(cat "$out/err")"
  same_run cavity "$out/$method.1" "$out/$method.2"
  [ "$(grep -c 'parameter 1000 ' "$out/log")" -eq 1 ] || fail "$method: the progress is not printed once: $(cat "$out/log")"
done
mpi 3 "$exe" cavity --n 33 --re 1000 --method rbf-fd --threads 1 --out "$out/rbf-fd.3" >/dev/null 2>"$out/err" ||
  fail "rbf-fd on 3 processes: $(cat "$out/err")"
same_run cavity "$out/rbf-fd.1" "$out/rbf-fd.3"
# The 3 pieces of the finest level tile the square without a seam, copies carrying their owners' values.
/usr/bin/python3 "$(dirname "$0")/vtu_fields.py" --tiling "$out/rbf-fd.3/cavity_0000.pvtu" 1 $((2 * 32 * 32)) ||
  fail "the cavity's VTK pieces on 3 processes do not tile the square"
args=(cavity --n 41 --newton-coarsest 21 --re 400 --threads 1)
"$exe" "${args[@]}" --out "$out/sequence.1" >/dev/null 2>"$out/err" || fail "the grid sequence on 1 process: $(cat "$out/err")"
mpi 2 "$exe" "${args[@]}" --out "$out/sequence.2" >"$out/log" 2>"$out/err" ||
  fail "the grid sequence on 2 processes: $(cat "$out/err")"
grep -q "newton 21^2" "$out/log" && grep -q "newton 41^2" "$out/log" || fail "no grid sequence 21^2 -> 41^2: $(cat "$out/log")"
same_run cavity "$out/sequence.1" "$out/sequence.2"
# natconv: the temperature's Neumann rows (adiabatic y = 0, 1) use a second engine's gradient,
# and both engines' stencils set the halo.
for method in rbf-fd gsph; do
  args=(natconv --n 33 --ra 1e5 --method "$method" --kernel W3 --threads 1)
  "$exe" "${args[@]}" --out "$out/natconv.$method.1" >/dev/null 2>"$out/err" ||
    fail "natconv $method on 1 process: $(cat "$out/err")"
  for p in 2 3; do
    mpi "$p" "$exe" "${args[@]}" --out "$out/natconv.$method.$p" >/dev/null 2>"$out/err" ||
      fail "natconv $method on $p processes: $(cat "$out/err")"
    same_run natconv "$out/natconv.$method.1" "$out/natconv.$method.$p"
  done
done
# The cavity's march (explicit RK, distributed direct projection) without the extrapolation:
# to t = 2 on 2 (GSPH-W3, 73 steps) and 3 (RBF-FD, 302 steps) processes; then a checkpoint written on 2
# processes finishes on 1, and one written on 1 finishes on 2, each on the uninterrupted
# run's last frame.
for case in "gsph 2" "rbf-fd 3"; do
  read -r method p <<<"$case"
  args=(cavity --n 33 --re 100 --solver march --extrapolation-interval 0 --max-time 2 --method "$method" --threads 1)
  "$exe" "${args[@]}" --out "$out/march.$method.1" >/dev/null 2>"$out/err" || fail "march $method on 1 process: $(cat "$out/err")"
  mpi "$p" "$exe" "${args[@]}" --out "$out/march.$method.$p" >/dev/null 2>"$out/err" ||
    fail "march $method on $p processes: $(cat "$out/err")"
  for f in u v p vorticity; do fields "$out/march.$method.1/cavity_0001.vtu" "$out/march.$method.$p/cavity_0001.pvtu" "$f"; done
  compare "$out/march.$method.1" "$out/march.$method.$p" centerline_u.csv
done
args=(cavity --n 21 --re 100 --solver march --extrapolation-interval 0 --threads 1)
"$exe" "${args[@]}" --max-time 4 --out "$out/restart.whole" >/dev/null 2>"$out/err" || fail "the uninterrupted march: $(cat "$out/err")"
mpi 2 "$exe" "${args[@]}" --max-time 2 --checkpoint-interval 1 --out "$out/restart.2to1" >/dev/null 2>"$out/err" &&
  "$exe" "${args[@]}" --max-time 4 --restart "$out/restart.2to1" --out "$out/restart.2to1" >/dev/null 2>"$out/err" ||
  fail "the march checkpointed on 2 processes and restarted on 1: $(cat "$out/err")"
"$exe" "${args[@]}" --max-time 2 --checkpoint-interval 1 --out "$out/restart.1to2" >/dev/null 2>"$out/err" &&
  mpi 2 "$exe" "${args[@]}" --max-time 4 --restart "$out/restart.1to2" --out "$out/restart.1to2" >/dev/null 2>"$out/err" ||
  fail "the march checkpointed on 1 process and restarted on 2: $(cat "$out/err")"
for f in u v p; do
  fields "$out/restart.whole/cavity_0001.vtu" "$out/restart.2to1/cavity_0002.vtu" "$f"
  fields "$out/restart.whole/cavity_0001.vtu" "$out/restart.1to2/cavity_0002.pvtu" "$f"
done
# The march with its steady-state extrapolation (RRE; norms summed over the processes, the
# least squares one tall-skinny QR): on 2 processes the same jump at the same time (t = 7.02 on
# 33^2, RBF-FD) and the 1-process run's fields to 1e-10; then checkpoints at t = 5, mid-window
# (five snapshots held, in node-set order), from 2 processes finished on 1 and from 1 on 2: the
# jump at t = 7.19 and the uninterrupted run's last frame to 1e-10.
args=(cavity --n 33 --re 100 --solver march --extrapolation-interval 1 --method rbf-fd --threads 1)
"$exe" "${args[@]}" --out "$out/rre.1" >"$out/rre.1.log" 2>"$out/err" || fail "the march with RRE on 1 process: $(cat "$out/err")"
mpi 2 "$exe" "${args[@]}" --out "$out/rre.2" >"$out/rre.2.log" 2>"$out/err" ||
  fail "the march with RRE on 2 processes: $(cat "$out/err")"
jumps=$(grep 'extrapolated towards' "$out/rre.1.log")
[ -n "$jumps" ] && [ "$jumps" = "$(grep 'extrapolated towards' "$out/rre.2.log")" ] ||
  fail "RRE on 2 processes did not jump as on 1: $(grep extrapolat "$out/rre.1.log" "$out/rre.2.log")"
last=$(cd "$out/rre.1" && ls cavity_*.vtu | tail -1)
for f in u v p; do fields "$out/rre.1/$last" "$out/rre.2/${last%.vtu}.pvtu" "$f"; done
args=(cavity --n 21 --re 100 --solver march --extrapolation-interval 1 --threads 1)
"$exe" "${args[@]}" --max-time 12 --out "$out/rre.whole" >"$out/log" 2>"$out/err" || fail "the uninterrupted RRE march: $(cat "$out/err")"
jump=$(grep 'extrapolated towards' "$out/log")
[ -n "$jump" ] || fail "the 21^2 RRE march did not jump"
mpi 2 "$exe" "${args[@]}" --max-time 5 --checkpoint-interval 1 --out "$out/rre.2to1" >/dev/null 2>"$out/err" &&
  "$exe" "${args[@]}" --max-time 12 --restart "$out/rre.2to1" --out "$out/rre.2to1" >"$out/log.2to1" 2>"$out/err" ||
  fail "the RRE march checkpointed on 2 processes and restarted on 1: $(cat "$out/err")"
"$exe" "${args[@]}" --max-time 5 --checkpoint-interval 1 --out "$out/rre.1to2" >/dev/null 2>"$out/err" &&
  mpi 2 "$exe" "${args[@]}" --max-time 12 --restart "$out/rre.1to2" --out "$out/rre.1to2" >"$out/log.1to2" 2>"$out/err" ||
  fail "the RRE march checkpointed on 1 process and restarted on 2: $(cat "$out/err")"
[ "$jump" = "$(grep 'extrapolated towards' "$out/log.2to1")" ] && [ "$jump" = "$(grep 'extrapolated towards' "$out/log.1to2")" ] ||
  fail "the restarted RRE marches did not jump as the uninterrupted one"
for f in u v p; do
  fields "$out/rre.whole/cavity_0001.vtu" "$out/rre.2to1/cavity_0002.vtu" "$f"
  fields "$out/rre.whole/cavity_0001.vtu" "$out/rre.1to2/cavity_0002.pvtu" "$f"
done
# natconv's march: the temperature's distributed insertion in every stage, to t = 0.02 on
# 2 (GSPH-W3, 26 steps) and 3 (RBF-FD, 285 steps) processes.
for case in "gsph 2" "rbf-fd 3"; do
  read -r method p <<<"$case"
  args=(natconv --n 33 --ra 1e4 --solver march --max-time 0.02 --method "$method" --kernel W3 --threads 1)
  "$exe" "${args[@]}" --out "$out/natmarch.$method.1" >/dev/null 2>"$out/err" ||
    fail "natconv march $method on 1 process: $(cat "$out/err")"
  mpi "$p" "$exe" "${args[@]}" --out "$out/natmarch.$method.$p" >/dev/null 2>"$out/err" ||
    fail "natconv march $method on $p processes: $(cat "$out/err")"
  for f in u v T p; do fields "$out/natmarch.$method.1/natconv_0001.vtu" "$out/natmarch.$method.$p/natconv_0001.pvtu" "$f"; done
done
echo "expect_distributed_steady: ok"
