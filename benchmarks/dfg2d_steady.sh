#!/usr/bin/env bash
# Benchmark: the DFG "flow around a cylinder" 2D-1 (Schäfer & Turek 1996, Re 20) with
# `meshfree flow` on examples/geometry/dfg2d_re20.toml and on two finer copies of it, against the
# reference values c_D = 5.57953523384, c_L = 0.010618937712, dp = 0.11752016697: the
# coefficients, their relative errors, the node counts and the wall times.
# Usage: benchmarks/dfg2d_steady.sh [build-dir] [extra options for meshfree flow]
set -euo pipefail
build=${1:-build}
shift || true
here=$(cd "$(dirname "$0")" && pwd)
geometry=$here/../examples/geometry/dfg2d_re20.toml
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
sed 's|^h = 0.02|h = 0.01|; s|^h = 0.003|h = 0.002|' "$geometry" >"$out/mid.toml"
sed 's|^h = 0.02|h = 0.007|; s|^h = 0.003|h = 0.0015|' "$geometry" >"$out/fine.toml"
for run in coarse mid fine; do
  g=$geometry
  [ "$run" != coarse ] && g=$out/$run.toml
  /usr/bin/time -f "%e" -o "$out/$run.time" "$build/meshfree" flow --geometry "$g" \
    --force-part cylinder --reference-speed 0.2 --reference-length 0.1 \
    --probes 0.15,0.2,0.25,0.2 --no-vtk "$@" --out "$out/$run" \
    >"$out/$run.log" 2>&1 || echo "dfg2d_steady: $run failed: $(tail -1 "$out/$run.log")"
done
/usr/bin/python3 - "$out" <<'PY'
import json, os, sys
out = sys.argv[1]
ref = {"c_d": 5.57953523384, "c_l": 0.010618937712, "delta_p": 0.11752016697}
print(f"{'run':7} {'nodes':>7} {'status':>11} {'c_D':>9} {'c_L':>9} {'dp':>9} {'err c_D':>8} {'err dp':>8} {'wall s':>7}")
for run in ("coarse", "mid", "fine"):
    s = json.load(open(os.path.join(out, run, "summary.json")))
    m = s.get("metrics", {})
    wall = open(os.path.join(out, run + ".time")).read().split()[-1]
    if s["status"] != "ok":
        print(f"{run:7} {'':>7} {s['status']:>11} {s.get('error', '')[:60]}")
        continue
    e = {k: (m[k] - v) / v for k, v in ref.items()}
    print(f"{run:7} {m['nodes']:7d} {s['status']:>11} {m['c_d']:9.4f} {m['c_l']:9.4f} "
          f"{m['delta_p']:9.4f} {e['c_d']:8.1%} {e['delta_p']:8.1%} {float(wall):7.1f}")
print("reference", f"c_D {ref['c_d']}, c_L {ref['c_l']}, dp {ref['delta_p']}")
PY
