#!/usr/bin/env bash
# meshfree flow --adapt-cycles on the DFG benchmark 2D-1 (examples/geometry/dfg2d_re20.toml,
# 2640 generated nodes): two solve -> estimate -> refine cycles. Each cycle adds nodes, every node
# lies in the channel outside the cylinder, the refined nodes on the cylinder lie on it, and the
# drag coefficient moves towards the reference c_D = 5.57953523384 (measured: +0.61 % on the
# generated nodes, -0.22 % and -0.08 % after one and two cycles, docs/geometry.md); Newton
# restarts from the transferred state in fewer steps than the first solve's continuation. Plane
# Poiseuille flow stays exact through the cycles. A refinement beyond --max-nodes stops with
# exit 3 and a failed summary; the adaptive options are checked.
# Usage: expect_flow_adaptive.sh EXE OUT
set -u
exe=$1 out=$2
fail() { echo "expect_flow_adaptive: $*"; exit 1; }
subcommand=flow
. "$(dirname "$0")/refusal_helpers.sh"
rm -rf "$out" && mkdir -p "$out"
examples=$(dirname "$0")/../../examples/geometry
dfg=(flow --geometry "$examples/dfg2d_re20.toml" --force-part cylinder --reference-speed 0.2
  --reference-length 0.1 --probes 0.15,0.2,0.25,0.2)

"$exe" "${dfg[@]}" --adapt-cycles 2 --out "$out/adaptive" >"$out/adaptive.log" 2>&1 ||
  fail "the adaptive DFG run failed: $(tail -3 "$out/adaptive.log")"
/usr/bin/python3 - "$out/adaptive" <<'P' || fail "the adaptive cycles are off"
import csv, json, sys
import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy
run = sys.argv[1]
s = json.load(open(f"{run}/summary.json"))
assert s["status"] == "ok", s["status"]
rows = [r for r in csv.DictReader(l for l in open(f"{run}/cycles.csv") if not l.startswith("#"))]
cycles = s["metrics"]["cycles"]
assert len(rows) == len(cycles) == 3, (len(rows), len(cycles))
ref = 5.57953523384
err = [abs(float(r["c_d"]) / ref - 1) for r in rows]
nodes = [int(r["nodes"]) for r in rows]
steps = [int(r["newton_iterations"]) for r in rows]
print("expect_flow_adaptive: nodes", nodes, "c_D errors", [f"{e:.3%}" for e in err], "Newton steps", steps)
assert nodes[0] < nodes[1] < nodes[2], nodes
assert err[2] < 0.003 and err[2] < err[0] / 2, err
assert s["metrics"]["c_d"] == float(rows[-1]["c_d"]) or abs(s["metrics"]["c_d"] / float(rows[-1]["c_d"]) - 1) < 1e-11
assert all(n <= 4 for n in steps[1:]), steps
for k in range(3):
    r = vtk.vtkXMLUnstructuredGridReader()
    r.SetFileName(f"{run}/flow_{k:04d}.vtu")
    r.Update()
    x = vtk_to_numpy(r.GetOutput().GetPoints().GetData())
    part = vtk_to_numpy(r.GetOutput().GetPointData().GetArray("part"))
    assert len(x) == nodes[k], (len(x), nodes[k])
    d = np.hypot(x[:, 0] - 0.2, x[:, 1] - 0.2)
    tol = 1e-12
    assert (x[:, 0] >= -tol).all() and (x[:, 0] <= 2.2 + tol).all(), "a node outside the channel"
    assert (x[:, 1] >= -tol).all() and (x[:, 1] <= 0.41 + tol).all(), "a node outside the channel"
    assert (d >= 0.05 - tol).all(), f"a node inside the cylinder: {d.min()}"
    on = np.abs(d - 0.05) < 1e-9
    assert on.sum() > 0 and (k == 0 or on.sum() > prev_on), (k, on.sum())
    prev_on = on.sum()
P

# Plane Poiseuille flow through two cycles: exact on the refined nodes too (the floor's drag 1.2
# and lift -2.4, the probes' 1.2), and the transferred state already the solution (RBF
# interpolation of degree 3 is exact on its quadratic velocity): Newton takes no step.
channel=(flow --geometry "$examples/channel_flow.toml" --nu 0.1 --force-part floor --probes 0.5,0.5,1.5,0.5)
"$exe" "${channel[@]}" --adapt-cycles 2 --no-vtk --out "$out/channel" >"$out/channel.log" 2>&1 ||
  fail "the adaptive channel failed: $(tail -3 "$out/channel.log")"
/usr/bin/python3 - "$out/channel" <<'P' || fail "the adaptive channel is not exact"
import csv, sys
rows = [r for r in csv.DictReader(l for l in open(f"{sys.argv[1]}/cycles.csv") if not l.startswith("#"))]
assert len(rows) == 3 and int(rows[0]["nodes"]) < int(rows[1]["nodes"]) < int(rows[2]["nodes"]), rows
for r in rows:
    for key, exact in (("drag", 1.2), ("lift", -2.4), ("delta_p", 1.2)):
        assert abs(float(r[key]) - exact) < 1e-8, (r["cycle"], key, r[key])
assert [int(r["newton_iterations"]) for r in rows[1:]] == [0, 0], rows
print("expect_flow_adaptive: channel exact on", [int(r["nodes"]) for r in rows], "nodes")
P

"$exe" "${channel[@]}" --adapt-cycles 1 --max-nodes 250 --no-vtk --out "$out/bound" >"$out/bound.log" 2>&1
rc=$?
[ $rc -eq 3 ] || fail "a refinement beyond --max-nodes: exit $rc, not 3: $(tail -2 "$out/bound.log")"
grep -q "refinement cycle 1 would have [0-9]* nodes, more than --max-nodes (250)" "$out/bound.log" ||
  fail "no message for the refinement beyond --max-nodes: $(tail -2 "$out/bound.log")"
grep -q '"status": "failed"' "$out/bound/summary.json" || fail "the bounded run's summary is not failed"
[ "$(grep -vc '^#' "$out/bound/cycles.csv")" -eq 2 ] || fail "the bounded run lost its first cycle's row"
expect_refusal "--adapt-cycles = 13: must be in \[0, 12\]" "${dfg[@]:1}" --adapt-cycles 13 --out "$out/r1"
expect_refusal "--refine-fraction = 1: must be in (0, 1)" "${dfg[@]:1}" --adapt-cycles 1 --refine-fraction 1 --out "$out/r2"
expect_refusal "--refine-fraction = 0.5: applies only with --adapt-cycles > 0" "${dfg[@]:1}" --refine-fraction 0.5 --out "$out/r3"
echo "expect_flow_adaptive: ok"
