#!/usr/bin/env bash
# Distributed runs: burgers3d, heat, poiseuille and derivative-study on 2 processes (mpirun -np 2, one thread
# each) give the 1-process run's numbers to 1e-10 (relative), for RBF-FD and GSPH, explicit and
# IMEX (at a stage tolerance of 1e-13), and heat on 3 processes too: burgers3d
# every L1 error sample, every velocity on the diagonal and u at every node of the last VTK frame;
# heat (grid and scattered layouts, whose Neumann side is split between the processes) every
# error norm, every profile value and T at every node of the last frame; summary.json records
# 2 processes whose owned nodes add up to the node count; burgers3d's processes generate their
# boxes of the grid (core/parallel/grid_block), and the stencil graph's splits (-mat_partitioning_type
# ptscotch, or current: the Morton curve's) give the same numbers, PT-Scotch with a smaller halo
# than Morton's, the boxes with no larger one. A bad option under mpirun exits 2 on both processes within seconds,
# reported once; a case that does not run distributed yet says so and exits 2; the VTK series
# is one piece per process and frame with a .pvtu each, listed in the .pvd; a diverging run
# exits 3 on both processes, SIGTERM stops both with the summary "interrupted", and a SIGTERM to
# one process alone ends the job with 143 within seconds. Checkpoints
# are in node-set order: a 2-process burgers3d checkpoint restarts on 1 and on 3 processes, a
# 3-process heat checkpoint on 2, and each ends with the uninterrupted 1-process run's numbers.
# Usage: expect_distributed.sh EXE OUT
set -u
exe=$1 out=$2
fail() { echo "expect_distributed: $*"; exit 1; }
. "$(dirname "$0")/distributed_helpers.sh"
kernel() { [ "$1" = gsph ] && echo "--kernel W3"; }  # GSPH's kernel (other methods refuse it)
for method in rbf-fd gsph; do
  args=(burgers3d --n 13 --nu 0.1 --method "$method" --times 0.05,0.1 --no-vtk)
  "$exe" "${args[@]}" --threads 1 --out "$out/$method.1" >/dev/null 2>"$out/err" || fail "$method on 1 process: $(cat "$out/err")"
  mpi 2 "$exe" "${args[@]}" --threads 1 --out "$out/$method.2" >"$out/log" 2>"$out/err" ||
    fail "$method on 2 processes: $(cat "$out/err")"
  compare "$out/$method.1" "$out/$method.2" l1_error.csv
  compare "$out/$method.1" "$out/$method.2" diagonal_profiles.csv
  /usr/bin/python3 - "$out/$method.2/summary.json" <<'P' || fail "$method: summary.json lacks the processes"
import json, sys
s = json.load(open(sys.argv[1]))
p = s["processes"]
assert s["status"] == "ok" and p["count"] == 2 and len(p["owned_nodes"]) == 2, p
assert sum(p["owned_nodes"]) == s["parameters"]["nodes"] == 13 ** 3, p
assert all(h > 0 for h in p["halo_nodes"]), p
assert p["partitioner"] == "grid", p  # each process generated its box (core/parallel/grid_block)
print("processes", p)
P
  [ "$(grep -c 'L1 error' "$out/log")" -eq 3 ] || fail "$method: the log is not printed once (by the first process)"
done
# The stencil graph's splits of the whole grid (core/parallel/graph_partition): PT-Scotch's and the
# unrefined Morton split (PETSc's -mat_partitioning_type current) give the same numbers; on the
# 13^3 graph PT-Scotch's halo is smaller than Morton's, and the generated boxes' no larger.
for split in ptscotch current; do
  mpi 2 "$exe" "${args[@]}" --threads 1 --out "$out/gsph.$split" -mat_partitioning_type $split >/dev/null 2>"$out/err" ||
    fail "gsph on 2 processes, split $split: $(cat "$out/err")"
  compare "$out/gsph.1" "$out/gsph.$split" l1_error.csv
  compare "$out/gsph.1" "$out/gsph.$split" diagonal_profiles.csv
done
/usr/bin/python3 - "$out/gsph.2/summary.json" "$out/gsph.ptscotch/summary.json" "$out/gsph.current/summary.json" <<'P' ||
import json, sys
grid, scotch, morton = (json.load(open(p))["processes"] for p in sys.argv[1:])
assert (scotch["partitioner"], morton["partitioner"]) == ("ptscotch", "current"), (scotch, morton)
print("halo nodes: boxes", grid["halo_nodes"], "PT-Scotch", scotch["halo_nodes"], "Morton", morton["halo_nodes"])
assert sum(scotch["halo_nodes"]) < sum(morton["halo_nodes"]), (scotch, morton)
assert sum(grid["halo_nodes"]) <= sum(morton["halo_nodes"]), (grid, morton)
P
  fail "the halos: PT-Scotch's is not smaller than Morton's, or the boxes' is larger"
start=$(date +%s)
mpi 2 "$exe" burgers3d --n 13 --nu -1 --out "$out/bad" >/dev/null 2>"$out/err"
rc=$?
[ "$rc" -eq 2 ] || fail "a bad --nu under mpirun exited $rc, expected 2: $(cat "$out/err")"
[ "$(grep -c 'invalid parameter --nu = -1' "$out/err")" -eq 1 ] || fail "the bad --nu is not reported once: $(cat "$out/err")"
[ $(( $(date +%s) - start )) -le 30 ] || fail "the bad input took more than 30 s to stop both processes"
mpi 2 "$exe" burgers3d --n 13 --out "$out/bad" -mat_partitioning_type bogus >/dev/null 2>"$out/err"
rc=$?
[ "$rc" -eq 2 ] && [ "$(grep -c 'invalid parameter -mat_partitioning_type = bogus' "$out/err")" -eq 1 ] ||
  fail "an unknown partitioner under mpirun exited $rc, expected 2, reported once: $(cat "$out/err")"
mpi 2 "$exe" burgers2d-adaptive --out "$out/adaptive" >/dev/null 2>"$out/err"
rc=$?
[ "$rc" -eq 2 ] && grep -q "does not run distributed yet" "$out/err" ||
  fail "burgers2d-adaptive under mpirun exited $rc: $(cat "$out/err")"
# poiseuille: the periodic channel's folded rows (their image columns are the halo) and the
# paper's pressure iteration, whose wall values are one joint solve over the processes; 2
# processes with GSPH-W3 (21 rows), 3 with RBF-FD (15), to the end (steady, then as long again): u and p at
# every node of the last frame, the profiles and the error record; then a checkpoint from 2
# processes (at t = 2 L^2/nu) finishes on 1 with the uninterrupted run's last frame.
for case in "gsph 2 21" "rbf-fd 3 15"; do
  read -r method p n <<<"$case"
  args=(poiseuille --n "$n" --method "$method" $(kernel "$method") --threads 1)
  "$exe" "${args[@]}" --out "$out/pois.$method.1" >/dev/null 2>"$out/err" || fail "poiseuille $method on 1 process: $(cat "$out/err")"
  mpi "$p" "$exe" "${args[@]}" --out "$out/pois.$method.$p" >/dev/null 2>"$out/err" ||
    fail "poiseuille $method on $p processes: $(cat "$out/err")"
  last=$(cd "$out/pois.$method.1" && ls poiseuille_*.vtu | tail -1)
  for f in u u_exact p; do fields "$out/pois.$method.1/$last" "$out/pois.$method.$p/${last%.vtu}.pvtu" "$f"; done
  compare "$out/pois.$method.1" "$out/pois.$method.$p" profiles.csv 1e-10 1e-2
  /usr/bin/python3 - "$out/pois.$method.1/summary.json" "$out/pois.$method.$p/summary.json" <<'P' || fail "poiseuille $method: the summaries disagree"
import json, sys
a, b = (json.load(open(p))["metrics"] for p in sys.argv[1:])
assert a["steps"] == b["steps"] and a["steady_time"] == b["steady_time"], (a["steps"], b["steps"])
for k in ("max_relative_error_over_run", "final_relative_error"):
    assert abs(a[k] - b[k]) <= 1e-10, (k, a[k], b[k])  # relative to u_max already
print("poiseuille: steps", a["steps"], "final relative errors", a["final_relative_error"], b["final_relative_error"])
P
done
args=(poiseuille --n 21 --threads 1)
# The run ends at 2.83 L^2/nu; its last checkpoint (every 1 L^2/nu) is at t = 2.
mpi 2 "$exe" "${args[@]}" --checkpoint-interval 1 --out "$out/pois.restart" >/dev/null 2>"$out/err" ||
  fail "poiseuille with checkpoints on 2 processes: $(cat "$out/err")"
"$exe" "${args[@]}" --restart "$out/pois.restart" --out "$out/pois.restart" >"$out/log" 2>"$out/err" ||
  fail "poiseuille restarted on 1 process: $(cat "$out/err")"
grep -q "restarted from .* at t = 2 " "$out/log" || fail "poiseuille did not restart at t = 2: $(cat "$out/log")"
last=$(cd "$out/pois.gsph.1" && ls poiseuille_*.vtu | tail -1)
fields "$out/pois.gsph.1/$last" "$out/pois.restart/$last" u
# derivative-study: every method's errors at two sizes and mean stencil sizes (not the build
# times) equal the 1-process run's, on 2 and 3 processes; the exact field in the VTK pieces too.
# An error norm is a small difference of O(1) numbers (|du/dx| <= 1, |lap u| <= 5 here): it is
# compared relative to the field's scale, at least 1, as the VTK fields are (RBF-FD's weights
# from local systems numbered in another order differ by ~1e-12 of the Laplacian there).
args=(derivative-study --n 11,21 --threads 1)
"$exe" "${args[@]}" --out "$out/study.1" >/dev/null 2>"$out/err" || fail "derivative-study on 1 process: $(cat "$out/err")"
for p in 2 3; do
  mpi "$p" "$exe" "${args[@]}" --out "$out/study.$p" >/dev/null 2>"$out/err" ||
    fail "derivative-study on $p processes: $(cat "$out/err")"
  /usr/bin/python3 - "$out/study.1/errors.csv" "$out/study.$p/errors.csv" <<'P' || fail "derivative-study on $p processes differs"
import csv, sys
def rows(p):
    r = [x for x in csv.reader(open(p)) if x and not x[0].startswith("#")]
    return [dict(zip(r[0], x)) for x in r[1:]]
a, b = rows(sys.argv[1]), rows(sys.argv[2])
assert len(a) == len(b) == 24, (len(a), len(b))
worst = 0.0
for ra, rb in zip(a, b):
    assert ra["method"] == rb["method"] and ra["operator"] == rb["operator"] and ra["n"] == rb["n"], (ra, rb)
    for k in ("max_all", "rms_all", "max_interior", "rms_interior", "mean_stencil_size"):
        x, y = float(ra[k]), float(rb[k])
        worst = max(worst, abs(x - y) / max(abs(x), abs(y), 1.0))
print(f"derivative-study: {len(a)} rows, largest relative difference {worst:.2e}")
sys.exit(0 if worst <= 1e-10 else 1)
P
  for f in laplacian_exact dudx_gsph-W3 laplacian_rbf-fd; do
    fields "$out/study.1/derivative-study_0001.vtu" "$out/study.$p/derivative-study_0001.pvtu" "$f"
  done
done
# heat: the Laplacian's and the Neumann rows' stencils both set the halo; the joint Neumann
# solve along y = 1 couples nodes of both processes.
for layout in grid scattered; do
  for method in rbf-fd gsph; do
    args=(heat --n 21 --layout "$layout" --method "$method" $(kernel "$method"))
    "$exe" "${args[@]}" --threads 1 --out "$out/heat.$layout.$method.1" >/dev/null 2>"$out/err" ||
      fail "heat $layout $method on 1 process: $(cat "$out/err")"
    mpi 2 "$exe" "${args[@]}" --threads 1 --out "$out/heat.$layout.$method.2" >"$out/log" 2>"$out/err" ||
      fail "heat $layout $method on 2 processes: $(cat "$out/err")"
    compare "$out/heat.$layout.$method.1" "$out/heat.$layout.$method.2" errors.csv
    compare "$out/heat.$layout.$method.1" "$out/heat.$layout.$method.2" profiles.csv
    fields "$out/heat.$layout.$method.1/heat_0003.vtu" "$out/heat.$layout.$method.2/heat_0003.pvtu" T
    [ "$(grep -c 'max error' "$out/log")" -eq 4 ] || fail "heat: the log is not printed once (by the first process)"
    grep -q '"count": 2' "$out/heat.$layout.$method.2/summary.json" || fail "heat: summary.json lacks the process count"
  done
  # The two pieces tile the square with the 1-process run's cells: the grid's, or on the
  # scattered layout the whole set's Delaunay triangles, each in the piece of its lowest node.
  /usr/bin/python3 - "$(dirname "$0")" "$out/heat.$layout.gsph" <<'P' || fail "heat $layout: the VTK pieces do not tile the square"
import sys
sys.path.insert(0, sys.argv[1])
import vtu_fields
print(vtu_fields.tiling(f"{sys.argv[2]}.2/heat_0003.pvtu", 1.0, len(vtu_fields.cells(f"{sys.argv[2]}.1/heat_0003.vtu"))))
P
done
# IMEX on 2 processes: the stage systems are one MPIAIJ system (GMRES with block Jacobi, where
# one process has ILU): at a stage tolerance of 1e-13 the fields agree to 1e-10 of their scale
# (T is O(1): profile values near T = 0 are compared relative to 1, as the VTK fields are; the
# solve's residual is 1e-13 of the field, whichever way the preconditioner's blocks fall), and
# the error norms (differences of nearly equal numbers) to 1e-8.
imex=(--scheme imex-ars343 --threads 1 -imex_ksp_rtol 1e-13)
"$exe" heat --n 21 --dt 1e-3 "${imex[@]}" --out "$out/heat.imex.1" >/dev/null 2>"$out/err" || fail "heat IMEX: $(cat "$out/err")"
mpi 2 "$exe" heat --n 21 --dt 1e-3 "${imex[@]}" --out "$out/heat.imex.2" >/dev/null 2>"$out/err" ||
  fail "heat IMEX on 2 processes: $(cat "$out/err")"
compare "$out/heat.imex.1" "$out/heat.imex.2" errors.csv 1e-8
compare "$out/heat.imex.1" "$out/heat.imex.2" profiles.csv 1e-10 1
fields "$out/heat.imex.1/heat_0003.vtu" "$out/heat.imex.2/heat_0003.pvtu" T
grep -q 'gmres+bjacobi' "$out/heat.imex.2/summary.json" || fail "heat IMEX on 2 processes: not the block Jacobi solve"
args=(burgers3d --n 13 --nu 0.25 --times 0.05,0.1 --no-vtk "${imex[@]}")
"$exe" "${args[@]}" --out "$out/b3.imex.1" >/dev/null 2>"$out/err" || fail "burgers3d IMEX: $(cat "$out/err")"
mpi 2 "$exe" "${args[@]}" --out "$out/b3.imex.2" >/dev/null 2>"$out/err" || fail "burgers3d IMEX on 2 processes: $(cat "$out/err")"
compare "$out/b3.imex.1" "$out/b3.imex.2" l1_error.csv 1e-8
compare "$out/b3.imex.1" "$out/b3.imex.2" diagonal_profiles.csv
# Two processes split the square along y, so one of them owns the whole Neumann side; on three
# the Morton split (-mat_partitioning_type current; PT-Scotch may leave the side to one) cuts the
# side between two of them (checked), and the joint solve spans processes.
for method in rbf-fd gsph; do
  mpi 3 "$exe" heat --n 21 --method "$method" $(kernel "$method") --threads 1 --out "$out/heat.3.$method" \
    -mat_partitioning_type current >/dev/null 2>"$out/err" ||
    fail "heat $method on 3 processes: $(cat "$out/err")"
  compare "$out/heat.grid.$method.1" "$out/heat.3.$method" errors.csv
  fields "$out/heat.grid.$method.1/heat_0003.vtu" "$out/heat.3.$method/heat_0003.pvtu" T
  /usr/bin/python3 - "$(dirname "$0")" "$out/heat.3.$method" <<'P' || fail "heat on 3 processes: the Neumann side is not split"
import sys
sys.path.insert(0, sys.argv[1])
import vtu_fields
owners = [sum(1 for p in vtu_fields.fields(f"{sys.argv[2]}/heat_0003_{k}.vtu")["Points"] if abs(p[1] - 1) < 1e-12)
          for k in range(3)]
print("Neumann side nodes per process:", owners)
print(vtu_fields.tiling(f"{sys.argv[2]}/heat_0003.pvtu", 1.0, 2 * 20 ** 2))  # 3 pieces of the square, no seam
sys.exit(0 if sum(1 for c in owners if c) >= 2 else 1)
P
done
# ... and the IMEX stage systems with the Neumann rows of two processes in them.
mpi 3 "$exe" heat --n 21 --dt 1e-3 "${imex[@]}" --out "$out/heat.imex.3" >/dev/null 2>"$out/err" ||
  fail "heat IMEX on 3 processes: $(cat "$out/err")"
fields "$out/heat.imex.1/heat_0003.vtu" "$out/heat.imex.3/heat_0003.pvtu" T
# VTK: one piece per process and frame, a .pvtu naming both, the .pvd listing the .pvtu files.
mpi 2 "$exe" burgers3d --n 13 --nu 0.1 --times 0.05,0.1 --threads 1 --out "$out/vtk" >/dev/null 2>"$out/err" ||
  fail "a distributed run with VTK failed: $(cat "$out/err")"
/usr/bin/python3 - "$out/vtk" "$(dirname "$0")" <<'P' || fail "the VTK pieces are not a complete series"
import os, re, sys
d = sys.argv[1]
sys.path.insert(0, sys.argv[2])
import vtu_fields
pvd = open(os.path.join(d, "burgers3d.pvd")).read()
frames = re.findall(r'file="([^"]+)"', pvd)
assert frames == [f"burgers3d_{k:04d}.pvtu" for k in range(3)], frames
for f in frames:
    text = open(os.path.join(d, f)).read()
    pieces = re.findall(r'<Piece Source="([^"]+)"', text)
    assert pieces == [f[:-5] + "_0.vtu", f[:-5] + "_1.vtu"], pieces
    assert 'Name="velocity"' in text and 'Name="u_exact"' in text, text[:400]
    # Each node once as its owner's (the copies of other pieces' nodes that close the cells
    # across the seam are marked as duplicates), and the cells tile the cube: 6 Kuhn
    # tetrahedra a grid cell, total volume 1.
    assert len(vtu_fields.fields(os.path.join(d, f))["Points"]) == 13 ** 3
    print(f, vtu_fields.tiling(os.path.join(d, f), 1.0, 6 * 12 ** 3))
assert not os.path.exists(os.path.join(d, ".pieces")), "the staging folder is left"
print("vtk pieces:", frames)
P
"$exe" burgers3d --n 13 --nu 0.1 --times 0.05,0.1 --threads 1 --out "$out/vtk.1" >/dev/null 2>"$out/err" ||
  fail "the 1-process run with VTK failed: $(cat "$out/err")"
fields "$out/vtk.1/burgers3d_0002.vtu" "$out/vtk/burgers3d_0002.pvtu" u
# A node file that cannot be written (a folder in its place) fails the run on both processes
# (exit 3, no hang), naming the file; summary.json says failed.
mkdir -p "$out/ck.fail/checkpoint.nodes.0"
mpi 2 "$exe" burgers3d --n 13 --nu 0.1 --times 0.1 --checkpoint-interval 0.05 --threads 1 --out "$out/ck.fail" \
  >/dev/null 2>"$out/err"
rc=$?
[ "$rc" -eq 3 ] || fail "an unwritable checkpoint node file: exit $rc, expected 3: $(cat "$out/err")"
[ "$(grep -c 'cannot open the checkpoint .*checkpoint.nodes.0' "$out/err")" -eq 2 ] ||
  fail "an unwritable checkpoint node file: not reported by both processes: $(cat "$out/err")"
grep -q '"status": "failed"' "$out/ck.fail/summary.json" || fail "an unwritable checkpoint node file: summary.json is not failed"
# Checkpoints written by one process count, restarted on another (the last checkpoint of a
# finished run is at 0.09 of 0.1, or 0.06 of heat's 0.08).
ck=(burgers3d --n 13 --nu 0.1 --times 0.05,0.1 --checkpoint-interval 0.03 --threads 1)
"$exe" "${ck[@]}" --out "$out/ck.ref" >/dev/null 2>"$out/err" || fail "burgers3d with checkpoints: $(cat "$out/err")"
mpi 2 "$exe" "${ck[@]}" --out "$out/ck.2" >/dev/null 2>"$out/err" || fail "burgers3d with checkpoints on 2: $(cat "$out/err")"
for p in 1 3; do
  cp -r "$out/ck.2" "$out/ck.2to$p"
  mpi "$p" "$exe" "${ck[@]}" --restart "$out/ck.2to$p" --out "$out/ck.2to$p" >"$out/log" 2>"$out/err" ||
    fail "restart of a 2-process checkpoint on $p: $(cat "$out/err")"
  grep -q "restarted from .* at t = 0.09 (step [0-9]*, 2197 nodes)" "$out/log" || fail "restart on $p: $(cat "$out/log")"
  compare "$out/ck.ref" "$out/ck.2to$p" l1_error.csv
  compare "$out/ck.ref" "$out/ck.2to$p" diagonal_profiles.csv
  # The last frame is a .vtu on 1 process, a .pvtu of 3 pieces on 3 (the .pvd lists both kinds).
  fields "$out/ck.ref/burgers3d_0002.vtu" "$(ls "$out/ck.2to$p"/burgers3d_0002.*vtu)" u
  grep -q 'burgers3d_0001.pvtu' "$out/ck.2to$p/burgers3d.pvd" || fail "the restart on $p lost the earlier frames"
  # The kept frames are the 2-process run's files, untouched (a process that numbered its frames
  # from 0 once overwrote the first frame's piece).
  for f in "$out/ck.2"/burgers3d_000[01]*; do
    cmp -s "$f" "$out/ck.2to$p/${f##*/}" || fail "the restart on $p changed the kept frame file ${f##*/}"
  done
done
# A checkpoint whose node file is gone is a bad --restart (exit 2 on both processes).
cp -r "$out/ck.2" "$out/ck.nofile"
rm -f "$out/ck.nofile"/checkpoint.nodes.*
mpi 2 "$exe" "${ck[@]}" --restart "$out/ck.nofile" --out "$out/ck.nofile" >/dev/null 2>"$out/err"
rc=$?
[ "$rc" -eq 2 ] && grep -q "invalid parameter --restart: cannot open" "$out/err" ||
  fail "a restart without the node file: exit $rc: $(cat "$out/err")"
ck=(heat --n 21 --method gsph --kernel W3 --checkpoint-interval 0.03 --threads 1)
"$exe" "${ck[@]}" --out "$out/hk.ref" >/dev/null 2>"$out/err" || fail "heat with checkpoints: $(cat "$out/err")"
mpi 3 "$exe" "${ck[@]}" --out "$out/hk.3" >/dev/null 2>"$out/err" || fail "heat with checkpoints on 3: $(cat "$out/err")"
mpi 2 "$exe" "${ck[@]}" --restart "$out/hk.3" --out "$out/hk.3" >"$out/log" 2>"$out/err" ||
  fail "restart of a 3-process heat checkpoint on 2: $(cat "$out/err")"
grep -q "restarted from .* at t = 0.06" "$out/log" || fail "heat restart on 2: $(cat "$out/log")"
compare "$out/hk.ref" "$out/hk.3" errors.csv
compare "$out/hk.ref" "$out/hk.3" profiles.csv
fields "$out/hk.ref/heat_0003.vtu" "$out/hk.3/heat_0003.pvtu" T
# A diverging run stops both processes with exit 3 (each names what it saw), none hangs.
start=$(date +%s)
mpi 2 "$exe" burgers3d --n 11 --nu 0.25 --dt 1 --times 0.05,5,10 --threads 1 --no-vtk --out "$out/diverge" >/dev/null 2>"$out/err"
rc=$?
[ "$rc" -eq 3 ] || fail "a diverging distributed run exited $rc, expected 3: $(cat "$out/err")"
[ "$(grep -c 'run failed: run left the possible range at step 2' "$out/err")" -eq 2 ] ||
  fail "the divergence is not reported by both processes at the same step: $(cat "$out/err")"
grep -q '"status": "failed"' "$out/diverge/summary.json" || fail "summary.json of the diverging run does not say failed"
[ $(( $(date +%s) - start )) -le 30 ] || fail "the diverging run took more than 30 s to stop"
# SIGTERM to mpirun: both processes stop at the same step, the summary says interrupted.
mpirun --oversubscribe -np 2 "$exe" burgers3d --n 21 --nu 0.05 --method rbf-fd --times 5 --threads 1 --no-vtk \
  --out "$out/term" >/dev/null 2>"$out/err" &
pid=$!  # mpirun itself, which forwards the signal to both processes
# Into the time loop first (the first frame written): Open MPI follows its SIGTERM with a
# SIGKILL after a short grace, which the operator build would not survive.
for _ in $(seq 1 600); do [ -s "$out/term/l1_error.csv" ] && break; sleep 0.1; done
sleep 1
kill -TERM "$pid"
start=$(date +%s)
wait "$pid"
[ $(( $(date +%s) - start )) -le 30 ] || fail "SIGTERM took more than 30 s to stop the distributed run"
grep -q '"status": "interrupted"' "$out/term/summary.json" || fail "after SIGTERM summary.json says $(grep status "$out/term/summary.json")"
# SIGTERM to one process alone inside the operators' build (a batch system's kill, say): it stops
# at its own next check while the other waits for it in a collective operation; the stopped one
# then ends the job (exit 143) within seconds instead of waiting in MPI's finalisation for ever.
mpirun --oversubscribe -np 2 "$exe" burgers3d --n 25 --method rbf-fd --times 0.05 --threads 1 --no-vtk \
  --out "$out/term1" >/dev/null 2>"$out/err" &
pid=$!
for _ in $(seq 1 200); do [ -s "$out/term1/summary.json" ] && break; sleep 0.05; done
rank1=$(pgrep -P "$pid" | sort -n | tail -1)
[ -n "$rank1" ] || fail "no process of the 2-process run to signal"
kill -TERM "$rank1"
start=$(date +%s)
timeout 60 tail -s 0.1 --pid="$pid" -f /dev/null
wait "$pid"
rc=$?
[ $(( $(date +%s) - start )) -le 15 ] || fail "a SIGTERM to one process took more than 15 s to end the job"
[ "$rc" -eq 143 ] || fail "a SIGTERM to one process ended the job with $rc, not 143: $(cat "$out/err")"
echo "expect_distributed: SIGTERM to one process: exit 143 after $(( $(date +%s) - start )) s," \
  "$(grep -o 'still inside the run' "$out/err" || grep -o 'interrupted by a signal to another process' "$out/err")"
echo "expect_distributed: ok"
