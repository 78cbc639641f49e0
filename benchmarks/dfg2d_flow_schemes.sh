#!/usr/bin/env bash
# Benchmark: the flow's march schemes on DFG 2D-2 (Re 100, examples/geometry/dfg2d_re100.toml, or
# a copy with the spacing H and H_CYL on the cylinder) in one invocation, one after the other with
# one thread: SSP-RK3 (the baseline) and IMEX ARS(3,4,3) (the default: nu L and the
# hyperviscosity implicit) to t = T, the shedding figures over t >= T - 3; then the steady DFG
# 2D-1 on its 17,051-node spacing on 1 and 2 processes (mpirun, one thread each). Prints each
# run's figures and wall time and the ratios against the baselines.
# Usage: benchmarks/dfg2d_flow_schemes.sh [build-dir] [T (8)] [H (0.02)] [H_CYL (0.003)]
#   (T = 0 skips the march; the steady runs always come.)
set -euo pipefail
build=${1:-build}
t_end=${2:-8}
h=${3:-0.02}
hc=${4:-0.003}
exe=$(cd "$build" && pwd)/meshfree
[ -x "$exe" ] || { echo "dfg2d_flow_schemes.sh: no $exe (build first)" >&2; exit 2; }
here=$(cd "$(dirname "$0")" && pwd)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
export OMP_NUM_THREADS=1 OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
sed "s|^h = 0.02|h = $h|; s|^h = 0.003|h = $hc|" "$here/../examples/geometry/dfg2d_re100.toml" >"$out/re100.toml"
sed 's|^h = 0.02|h = 0.007|; s|^h = 0.003|h = 0.0015|' "$here/../examples/geometry/dfg2d_re20.toml" >"$out/re20.toml"
timed() {  # timed NAME COMMAND...: the command's wall time in $out/NAME.time
  local name=$1
  shift
  /usr/bin/time -f "%e" -o "$out/$name.time" "$@" >"$out/$name.log" 2>&1 ||
    echo "dfg2d_flow_schemes: $name failed: $(tail -1 "$out/$name.log")"
}
if [ "$t_end" != 0 ]; then
  for scheme in rk3 imex-ars343; do
    timed "$scheme" "$exe" flow --geometry "$out/re100.toml" --force-part cylinder --reference-speed 1 \
      --reference-length 0.1 --probes 0.15,0.2,0.25,0.2 --t-end "$t_end" \
      --measure-from "$(/usr/bin/python3 -c "print(max($t_end - 3, $t_end / 2))")" --scheme "$scheme" \
      --no-vtk --out "$out/$scheme"
  done
fi
steady=(flow --geometry "$out/re20.toml" --force-part cylinder --reference-speed 0.2 --reference-length 0.1
  --probes 0.15,0.2,0.25,0.2 --no-vtk)
timed steady1 "$exe" "${steady[@]}" --out "$out/steady1"
timed steady2 mpirun --oversubscribe -np 2 "$exe" "${steady[@]}" --out "$out/steady2"
/usr/bin/python3 - "$out" "$t_end" <<'PY'
import json, os, sys
out, t_end = sys.argv[1], float(sys.argv[2])
def run(name):
    p = os.path.join(out, name, "summary.json")
    s = json.load(open(p)) if os.path.exists(p) else {"status": "missing"}
    return s, float(open(os.path.join(out, name + ".time")).read().split()[-1]) if os.path.exists(os.path.join(out, name + ".time")) else float("nan")
if t_end > 0:
    print(f"DFG 2D-2 to t = {t_end:g} (one thread):")
    print(f"{'scheme':12} {'nodes':>6} {'steps':>7} {'dt':>9} {'c_D max':>9} {'c_L max':>9} {'St':>8} {'wall s':>7} {'ratio':>6}")
    base = None
    for scheme in ("rk3", "imex-ars343"):
        s, wall = run(scheme)
        if s["status"] != "ok":
            print(f"{scheme:12} {s['status']}")
            continue
        m = s["metrics"]
        base = base or wall
        st = m["st"] if m["st"] is not None else float("nan")
        print(f"{scheme:12} {m['nodes']:6d} {m['steps']:7d} {m['dt']:9.3g} {m['c_d_max']:9.5f} {m['c_l_max']:9.5f} "
              f"{st:8.5f} {wall:7.1f} {base / wall:6.2f}")
print("DFG 2D-1 steady on the 17,051-node spacing (one thread a process):")
base = None
for name, label in (("steady1", "1 process"), ("steady2", "2 processes")):
    s, wall = run(name)
    if s["status"] != "ok":
        print(f"{label:12} {s['status']}")
        continue
    base = base or wall
    print(f"{label:12} {s['metrics']['nodes']:6d} nodes  c_D {s['metrics']['c_d']:.12f}  wall {wall:6.1f} s  speed-up {base / wall:.2f}")
PY
