#!/usr/bin/env bash
# Benchmark: the DFG benchmark 2D-1 (Re 20) by meshfree and by its peer OpenFOAM in one
# invocation, two resolutions each: `meshfree flow` on examples/geometry/dfg2d_re20.toml's
# generated nodes and after two refinement cycles (--adapt-cycles 2), and simpleFoam (laminar,
# steady SIMPLEC, Gauss linear) on a blockMesh O-grid with N = 32 and 40 cells per quarter of
# the cylinder (benchmarks/dfg_openfoam.py). Prints c_D, c_L and delta p with their errors from
# the converged reference values, the node or cell counts and the wall times (meshfree: the whole
# run; OpenFOAM: simpleFoam alone, its mesh and inflow set-up not counted), and the ratio of the
# wall times at which each first has c_D within 0.1 %.
# Needs Debian's openfoam (apt-get install openfoam).
# Usage: benchmarks/dfg_vs_openfoam.sh [build-dir] [N1 N2]
set -euo pipefail
build=${1:-build}
resolutions=("${2:-32}" "${3:-40}")
here=$(cd "$(dirname "$0")" && pwd)
geometry=$here/../examples/geometry/dfg2d_re20.toml
[ -f /usr/share/openfoam/etc/bashrc ] || { echo "dfg_vs_openfoam: install openfoam first" >&2; exit 1; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
clock() { date +%s.%N; }
results=$out/results.txt
: >"$results"
for cycles in 0 2; do
  s=$(clock)
  "$build/meshfree" flow --geometry "$geometry" --force-part cylinder --reference-speed 0.2 \
    --reference-length 0.1 --probes 0.15,0.2,0.25,0.2 --adapt-cycles "$cycles" --no-vtk \
    --threads 2 --out "$out/meshfree.$cycles" >"$out/meshfree.$cycles.log" 2>&1
  e=$(clock)
  /usr/bin/python3 - "$out/meshfree.$cycles/summary.json" "$cycles" "$s" "$e" >>"$results" <<'P'
import json, sys
m = json.load(open(sys.argv[1]))["metrics"]
print(f"meshfree cycles={sys.argv[2]} {m['nodes']} {m['c_d']} {m['c_l']} {m['delta_p']} {float(sys.argv[4]) - float(sys.argv[3])}")
P
done
set +u
source /usr/share/openfoam/etc/bashrc >/dev/null 2>&1
set -u
for n in "${resolutions[@]}"; do
  d=$out/openfoam.$n
  /usr/bin/python3 "$here/dfg_openfoam.py" case "$d" "$n"
  (cd "$d" && blockMesh >log.blockMesh 2>&1 && postProcess -func writeCellCentres -time 0 >log.cc 2>&1)
  /usr/bin/python3 "$here/dfg_openfoam.py" inlet "$d"
  s=$(clock)
  (cd "$d" && simpleFoam >log.simpleFoam 2>&1)
  e=$(clock)
  read -r _ cd _ cl _ dp _ cells _ <<<"$(/usr/bin/python3 "$here/dfg_openfoam.py" eval "$d")"
  echo "openfoam N=$n $cells $cd $cl $dp $(/usr/bin/python3 -c "print($e - $s)")" >>"$results"
done
/usr/bin/python3 - "$results" <<'P'
import sys
ref = {"c_d": 5.57953523384, "c_l": 0.010618937712, "delta_p": 0.11752016697}
rows = [l.split() for l in open(sys.argv[1])]
print(f"{'code':9} {'run':10} {'nodes/cells':>11} {'c_D':>9} {'err':>8} {'c_L':>8} {'err':>8} {'dp':>8} {'err':>8} {'wall s':>7}")
first = {}
for code, run, n, cd, cl, dp, wall in rows:
    cd, cl, dp, wall = float(cd), float(cl), float(dp), float(wall)
    e = [cd / ref["c_d"] - 1, cl / ref["c_l"] - 1, dp / ref["delta_p"] - 1]
    print(f"{code:9} {run:10} {int(n):11d} {cd:9.5f} {e[0]:+8.2%} {cl:8.5f} {e[1]:+8.1%} {dp:8.5f} {e[2]:+8.2%} {wall:7.2f}")
    if abs(e[0]) <= 1e-3 and code not in first:
        first[code] = wall
print("reference c_D", ref["c_d"], "c_L", ref["c_l"], "dp", ref["delta_p"])
if len(first) == 2:
    print(f"wall time to c_D within 0.1 %: meshfree {first['meshfree']:.2f} s, OpenFOAM {first['openfoam']:.2f} s, "
          f"ratio {first['meshfree'] / first['openfoam']:.2f}")
else:
    print("c_D within 0.1 %:", ", ".join(f"{k} in {v:.2f} s" for k, v in first.items()) or "by neither", "(not both: no ratio)")
P
