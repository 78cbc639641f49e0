#!/usr/bin/env bash
# Benchmark: time per refinement cycle (marking, CGAL insertion/removal, stencils and
# operators, solution transfer) against node count, from `meshfree burgers2d-adaptive` to t = 0.25
# on 9^2, 17^2 and 33^2 lattices (3 levels): the incremental rebuild (rows of unchanged stencils
# copied, the default) against `--full-rebuild` in the same invocation, per cycle and per node;
# the same for `meshfree burgers3d-adaptive` on 9^3, 17^3 and 25^3 lattices (2 levels,
# to t = 0.1), with the cost per changed (inserted or removed) node, split into the phases of
# summary.json's metrics.adaptation.phase_seconds: the rebuild (marking and CGAL, node set, stencils,
# weights, transfer), which should follow the changed nodes, and the time-step bounds (power
# iterations on the new operators), which follow the total; and the wall time of the 1D demo
# (target: under 10 s).
# Usage: benchmarks/adapt_cycle.sh [build-dir]
set -euo pipefail
build=${1:-build}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for n0 in 9 17 33; do
  "$build/meshfree" burgers2d-adaptive --n0 "$n0" --times 0.25 --no-vtk --out "$out/n$n0" > "$out/n$n0.log"
  "$build/meshfree" burgers2d-adaptive --n0 "$n0" --times 0.25 --no-vtk --full-rebuild --out "$out/f$n0" > "$out/f$n0.log"
done
for n0 in 9 17 25; do
  "$build/meshfree" burgers3d-adaptive --n0 "$n0" --max-levels 2 --times 0.1 --no-vtk --out "$out/c$n0" > "$out/c$n0.log"
  "$build/meshfree" burgers3d-adaptive --n0 "$n0" --max-levels 2 --times 0.1 --no-vtk --full-rebuild --out "$out/g$n0" > "$out/g$n0.log"
done
start=$(date +%s%N)
"$build/meshfree" burgers1d-adaptive --no-vtk --out "$out/demo" > "$out/demo.log"
end=$(date +%s%N)
/usr/bin/python3 - "$out" "$(( (end - start) / 1000000 ))" <<'PY'
import csv, json, os, sys
out, demo_ms = sys.argv[1], int(sys.argv[2])
def cycle(run):
    s = json.load(open(os.path.join(out, run, "summary.json")))
    a = s["metrics"]["adaptation"]
    return s, a, a["seconds"] / max(1, a["passes"])
print(f"{'lattice':8} {'mean nodes':>10} {'passes':>6} {'full s/cycle':>12} {'incr s/cycle':>12} {'full/incr':>9} "
      f"{'rows copied':>11} {'us/node/cycle':>13} {'ms/changed':>10} {'adapt/total':>11}")
for label, runs in (("^2", [(n0, f"n{n0}", f"f{n0}") for n0 in (9, 17, 33)]),
                    ("^3", [(n0, f"c{n0}", f"g{n0}") for n0 in (9, 17, 25)])):
    for n0, inc_run, full_run in runs:
        s, a, inc = cycle(inc_run)
        _, _, full = cycle(full_run)
        rows = [r for r in csv.reader(l for l in open(os.path.join(out, inc_run, "node_count.csv")) if not l.startswith("#"))][1:]
        mean_nodes = sum(float(r[1]) for r in rows) / len(rows)
        copied = a["rows_copied"] / max(1, a["rows_copied"] + a["rows_computed"])
        changed = max(1, a["inserted"] + a["removed"])
        print(f"{n0:>3}{label}    {mean_nodes:10.0f} {a['passes']:6d} {full:12.4f} {inc:12.4f} {full / inc:9.2f} "
              f"{100 * copied:10.0f}% {1e6 * inc / mean_nodes:13.2f} {1e3 * a['seconds'] / changed:10.3f} "
              f"{a['seconds'] / s['timings']['total']:11.2f}")
print("\nIncremental rebuild by phase (seconds a pass; rebuild = marking + node_set + stencils + weights + transfer)")
print(f"{'lattice':8} {'mean nodes':>10} {'changed/pass':>12} {'rebuild s':>9} {'ms/changed':>10} {'us/node':>8} "
      f"{'marking':>8} {'stencils':>8} {'weights':>8} {'transfer':>8} {'bounds s':>8} {'us/node':>8}")
for label, n0, run in [("^2", n0, f"n{n0}") for n0 in (9, 17, 33)] + [("^3", n0, f"c{n0}") for n0 in (9, 17, 25)]:
    s, a, _ = cycle(run)
    ph = a["phase_seconds"]
    passes = max(1, ph["passes"])
    rows = [r for r in csv.reader(l for l in open(os.path.join(out, run, "node_count.csv")) if not l.startswith("#"))][1:]
    mean_nodes = sum(float(r[1]) for r in rows) / len(rows)
    changed = ph["changed_nodes"] / passes
    rebuild = sum(ph[k] for k in ("marking", "node_set", "stencils", "weights", "transfer")) / passes
    print(f"{n0:>3}{label}    {mean_nodes:10.0f} {changed:12.0f} {rebuild:9.4f} {1e3 * rebuild / max(1, changed):10.3f} "
          f"{1e6 * rebuild / mean_nodes:8.1f} {ph['marking'] / passes:8.4f} {ph['stencils'] / passes:8.4f} "
          f"{ph['weights'] / passes:8.4f} {ph['transfer'] / passes:8.4f} {ph['step_bounds'] / passes:8.4f} "
          f"{1e6 * ph['step_bounds'] / passes / mean_nodes:8.1f}")
print(f"1D demo (meshfree burgers1d-adaptive --no-vtk): {demo_ms / 1000:.2f} s wall")
PY
