#!/usr/bin/env bash
# Benchmark of issue 15: burgers3d RBF-FD on 1 and 2 processes (mpirun, one thread each), in one
# invocation: wall time, speed-up, the share of the time loop PETSc spends in the halo exchange
# (VecScatterBegin/End of the ghost updates, from -log_view), and the peak memory of each
# process; then the largest size, serially with two threads against 2 processes, for the
# memory a process needs (the operators and fields are per process, the coordinates global).
# Usage: benchmarks/distributed.sh [build-dir] [N] [T] [N_LARGE] [T_LARGE]
#   N (default 61) and T (default 0.02): the scaling run, burgers3d --n N --times T (0 skips it);
#   N_LARGE (default 101) and T_LARGE (default 0.002): the memory run (0 skips it).
set -euo pipefail
build=${1:-build}
n=${2:-61}
t=${3:-0.02}
n_large=${4:-101}
t_large=${5:-0.002}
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
l1 = max(e["l1_u"] for e in s["metrics"]["l1_error"])
print(f"{wall:.1f} {'/'.join(f'{p:.0f}' for p in peaks)} {100 * scatter / max(loop, 1e-9):.1f} {s['metrics']['steps']} {l1:.6e} {loop:.1f}")
P
}
row() { printf "| %-52s | %7s | %9s | %13s | %11s | %6s | %13s |\n" "$@"; }
row "run" "wall s" "loop s" "peak MB/proc" "halo share %" "steps" "worst L1"
row "---" "---" "---" "---" "---" "---" "---"
if [ "$n" -gt 0 ]; then
  args="burgers3d --n $n --method rbf-fd --times $t"
  read w1 m1 c1 s1 l1 p1 < <(run p1 1 1 $args)
  read w2 m2 c2 s2 l2 p2 < <(run p2 2 1 $args)
  row "$args, 1 process, 1 thread" "$w1" "$p1" "$m1" "$c1" "$s1" "$l1"
  row "... 2 processes, 1 thread each" "$w2" "$p2" "$m2" "$c2" "$s2" "$l2"
  /usr/bin/python3 -c "print(f'speed-up on 2 processes: {$w1 / $w2:.2f} (wall), {$p1 / max($p2, 1e-9):.2f} (time loop)')"
fi
if [ "$n_large" -gt 0 ]; then
  big="burgers3d --n $n_large --method rbf-fd --times $t_large"
  read w3 m3 c3 s3 l3 p3 < <(run big1 1 2 $big)
  read w4 m4 c4 s4 l4 p4 < <(run big2 2 1 $big)
  row "$big, 1 process, 2 threads" "$w3" "$p3" "$m3" "$c3" "$s3" "$l3"
  row "... 2 processes, 1 thread each" "$w4" "$p4" "$m4" "$c4" "$s4" "$l4"
fi
