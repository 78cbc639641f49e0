#!/usr/bin/env bash
# Benchmark: burgers3d RBF-FD on 1 and 2 processes (mpirun, one thread each), in one
# invocation, the 2-process run with its default split (each process generates its box of the
# grid, core/parallel/grid_block), then with the stencil graph's splits of the whole grid, PT-Scotch's and
# the Morton curve's (their halos and set-up times): wall time, speed-up, the share of the time loop (or solve) PETSc spends in
# scatters (VecScatterBegin/End from -log_view: the ghost updates, and the solvers' own), and
# the peak memory of each process; then the largest size, serially with two threads against 2 processes, for the
# memory a process needs (operators, fields and coordinates are per process);
# then the IMEX run (41^3, nu 0.25, ARS(3,4,3) to t = 1.5) on 1 and 2 processes,
# whose stage systems are one distributed GMRES solve; then the cavity at Re 1000 by Newton
# (GSPH-W3, grid-sequenced from 33^2) on 1 and 2 processes, one MPIAIJ Jacobian factorised by
# MUMPS. The accuracy column is burgers3d's worst L1 error, or the cavity's largest deviation
# from Erturk's centrelines; steps are time steps, or Newton steps.
# Usage: benchmarks/distributed.sh [build-dir] [N] [T] [N_LARGE] [T_LARGE] [N_IMEX] [N_CAVITY]
#   N (default 61) and T (default 0.02): the scaling run, burgers3d --n N --times T (0 skips it);
#   N_LARGE (default 101) and T_LARGE (default 0.002): the memory run (0 skips it);
#   N_IMEX (default 41): the IMEX run (0 skips it);
#   N_CAVITY (default 129): the cavity, cavity --n N_CAVITY --re 1000 (0 skips it).
set -euo pipefail
build=${1:-build}
n=${2:-61}
t=${3:-0.02}
n_large=${4:-101}
t_large=${5:-0.002}
n_imex=${6:-41}
n_cavity=${7:-129}
exe=$(cd "$build" && pwd)/meshfree
[ -x "$exe" ] || { echo "distributed.sh: no $exe (build first)" >&2; exit 2; }
command -v mpirun >/dev/null || { echo "distributed.sh: no mpirun (apt-get install openmpi-bin)" >&2; exit 2; }
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

run() {  # run NAME PROCS THREADS ARGS... -> "wall peak_MB_per_process scatter_share steps l1"
  local name=$1 procs=$2 threads=$3
  shift 3
  local start end
  start=$(date +%s.%N)
  OMP_NUM_THREADS=$threads mpirun --oversubscribe --bind-to none -np "$procs" "$exe" "$@" --threads "$threads" \
    --no-vtk --out "$out/$name" -log_view >"$out/$name.log" 2>&1 ||
    { echo "distributed.sh: $name failed:" >&2; tail -5 "$out/$name.log" >&2; exit 3; }
  end=$(date +%s.%N)
  /usr/bin/python3 - "$out/$name" "$out/$name.log" "$start" "$end" <<'P'
import json, re, sys
s = json.load(open(sys.argv[1] + "/summary.json"))
log = open(sys.argv[2]).read()
wall = float(sys.argv[4]) - float(sys.argv[3])
scatter = sum(float(m.group(1)) for m in re.finditer(r"^VecScatter(?:Begin|End)\s+\d+\s+[\d.]+\s+([\d.e+-]+)", log, re.M))
loop = s["timings"]["solve"]
peaks = s["processes"].get("peak_memory_mb", [s.get("peak_memory_mb", 0)])
m = s["metrics"]
if "l1_error" in m:
    accuracy = max(e["l1_u"] for e in m["l1_error"])
else:
    accuracy = max(max(d["max_abs_u"], d["max_abs_v"]) for d in m["deviation"] if d["source"].startswith("Erturk"))
print(f"{wall:.1f} {'/'.join(f'{p:.0f}' for p in peaks)} {100 * scatter / max(loop, 1e-9):.1f} {m['steps']} {accuracy:.6e} {loop:.1f}")
P
}
row() { printf "| %-52s | %7s | %9s | %13s | %11s | %6s | %13s |\n" "$@"; }
row "run" "wall s" "solve s" "peak MB/proc" "scatter share %" "steps" "accuracy"
row "---" "---" "---" "---" "---" "---" "---"
# pair NAME SERIAL_THREADS ARGS...: ARGS on 1 process with SERIAL_THREADS threads, then on 2
# processes with one thread each, as two rows; prints the speed-up when the serial run had 1.
pair() {
  local name=$1 threads=$2
  shift 2
  local w1 m1 c1 s1 l1 p1 w2 m2 c2 s2 l2 p2
  read -r w1 m1 c1 s1 l1 p1 < <(run "${name}1" 1 "$threads" "$@")
  read -r w2 m2 c2 s2 l2 p2 < <(run "${name}2" 2 1 "$@")
  row "$*, 1 process, $threads thread(s)" "$w1" "$p1" "$m1" "$c1" "$s1" "$l1"
  row "... 2 processes, 1 thread each" "$w2" "$p2" "$m2" "$c2" "$s2" "$l2"
  [ "$threads" -eq 1 ] &&
    /usr/bin/python3 -c "print(f'speed-up on 2 processes: {$w1 / $w2:.2f} (wall), {$p1 / max($p2, 1e-9):.2f} (time loop or solve)')"
  return 0
}
[ "$n" -gt 0 ] && pair scale 1 burgers3d --n "$n" --method rbf-fd --times "$t"
if [ "$n" -gt 0 ]; then
  # The same on 2 processes split by the stencil graph of the whole grid: PT-Scotch's split, and
  # the Morton curve's alone; the three splits' halos and set-up times.
  read -r w m c s l p < <(run scales 2 1 burgers3d --n "$n" --method rbf-fd --times "$t" -mat_partitioning_type ptscotch)
  row "... 2 processes, PT-Scotch split (-mat_partitioning_type ptscotch)" "$w" "$p" "$m" "$c" "$s" "$l"
  read -r w m c s l p < <(run scalem 2 1 burgers3d --n "$n" --method rbf-fd --times "$t" -mat_partitioning_type current)
  row "... 2 processes, Morton split (-mat_partitioning_type current)" "$w" "$p" "$m" "$c" "$s" "$l"
  /usr/bin/python3 - "$out/scale2/summary.json" "$out/scales/summary.json" "$out/scalem/summary.json" <<'P'
import json, sys
for label, path in zip(("Generated boxes", "PT-Scotch", "Morton"), sys.argv[1:]):
    s = json.load(open(path))
    p = s["processes"]
    print(f"{label} split ({p['partitioner']}): halo nodes {p['halo_nodes']}, owned {p['owned_nodes']}, "
          f"set-up {s['timings']['setup']:.2f} s, operator build {s['timings']['operator_build']:.2f} s")
P
fi
[ "$n_large" -gt 0 ] && pair big 2 burgers3d --n "$n_large" --method rbf-fd --times "$t_large"
[ "$n_imex" -gt 0 ] && pair imex 1 burgers3d --n "$n_imex" --nu 0.25 --method rbf-fd --scheme imex-ars343
[ "$n_cavity" -gt 0 ] && pair cavity 1 cavity --n "$n_cavity" --re 1000
exit 0
