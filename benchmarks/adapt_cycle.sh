#!/usr/bin/env bash
# Benchmark of issue 5: time per refinement cycle (marking, CGAL insertion/removal, stencils and
# operators, solution transfer) against node count, from `meshfree burgers2d-adaptive` to t = 0.25
# on 9^2, 17^2 and 33^2 lattices (3 levels), with the per-cycle time per node relative to the
# smallest run of this invocation; and the wall time of the 1D demo (target: under 10 s).
# Usage: benchmarks/adapt_cycle.sh [build-dir]
set -euo pipefail
build=${1:-build}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for n0 in 9 17 33; do
  "$build/meshfree" burgers2d-adaptive --n0 "$n0" --times 0.25 --no-vtk --out "$out/n$n0" > "$out/n$n0.log"
done
start=$(date +%s%N)
"$build/meshfree" burgers1d-adaptive --no-vtk --out "$out/demo" > "$out/demo.log"
end=$(date +%s%N)
/usr/bin/python3 - "$out" "$(( (end - start) / 1000000 ))" <<'PY'
import csv, json, os, sys
out, demo_ms = sys.argv[1], int(sys.argv[2])
print(f"{'lattice':8} {'mean nodes':>10} {'passes':>6} {'s/cycle':>9} {'us/node/cycle':>14} {'ratio':>6} {'adapt/total':>11}")
base = None
for n0 in (9, 17, 33):
    s = json.load(open(os.path.join(out, f"n{n0}", "summary.json")))
    a = s["metrics"]["adaptation"]
    rows = [r for r in csv.reader(l for l in open(os.path.join(out, f"n{n0}", "node_count.csv")) if not l.startswith("#"))][1:]
    mean_nodes = sum(float(r[1]) for r in rows) / len(rows)
    per_cycle = a["seconds"] / max(1, a["passes"])
    per_node = 1e6 * per_cycle / mean_nodes
    base = base or per_node
    print(f"{n0:>3}^2    {mean_nodes:10.0f} {a['passes']:6d} {per_cycle:9.4f} {per_node:14.2f} {per_node / base:6.2f} "
          f"{a['seconds'] / s['timings']['total']:11.2f}")
print(f"1D demo (meshfree burgers1d-adaptive --no-vtk): {demo_ms / 1000:.2f} s wall")
PY
