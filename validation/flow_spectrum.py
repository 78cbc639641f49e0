"""The spectrum of the unsteady flow's projected operator (docs/geometry.md, "The unsteady flow").

M = P F, linearised about a steady flow on a geometry file's nodes: F the momentum on the non-wall
velocities (advection by the steady flow and its gradient, nu L, the hyperviscosity
- c U h^3 L L), P = I - G A^-1 D the projection of core/flow/pressure_projection (A = D.P.G at
the interior nodes, n.G at the walls and inflows, phi = 0 at the outflow). Prints the rightmost
eigenvalues of M with the node where each eigenvector peaks, the moduli of M's and F's largest
eigenvalues, and SSP-RK3's amplification at a few steps. Dense: a few thousand nodes.

    meshfree flow --geometry examples/geometry/dfg2d_re100.toml --force-part cylinder --out runs/steady100
    /usr/bin/python3 validation/flow_spectrum.py examples/geometry/dfg2d_re100.toml \\
        runs/steady100/flow_0000.vtu --hyperviscosity 0.0625
"""
import argparse
import os
import sys

import numpy as np
import scipy.linalg as la
import vtk
from vtk.util.numpy_support import vtk_to_numpy

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "build", "python"))
import meshfree as mf  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("geometry")
    ap.add_argument("steady_vtu", help="the steady flow on the same nodes (flow_0000.vtu of meshfree flow)")
    ap.add_argument("--hyperviscosity", type=float, default=1.0 / 16.0)
    ap.add_argument("--nu", type=float, default=1e-3)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--rbf-fd-degree", type=int, default=3)
    ap.add_argument("--steps", type=float, nargs="*", default=[1.17e-4, 2e-4])
    a = ap.parse_args()

    g = mf.read_geometry(a.geometry)
    nodes = g.nodes(seed=a.seed)
    x = np.array(nodes.positions)
    n = len(x)
    parts = np.array(nodes.parts)
    h = np.array(nodes.spacings)
    normal = np.array(nodes.normals)[:, :2]
    # The flow's rows: the nodes of an outflow part are outflow, but for those at a corner of the
    # bounding box (on a wall too: the channels this is for have their outlet on a box side).
    outflow_parts = [k for k, name in enumerate(g.part_names) if name in ("outlet", "outflow")]
    lo, hi = x.min(axis=0), x.max(axis=0)
    at_side = (np.abs(x - lo) < 1e-9) | (np.abs(x - hi) < 1e-9)
    corner = at_side[:, 0] & at_side[:, 1]
    outflow = np.isin(parts, outflow_parts) & ~corner
    wall = (parts >= 0) & ~outflow

    r = vtk.vtkXMLUnstructuredGridReader()
    r.SetFileName(a.steady_vtu)
    r.Update()
    points = vtk_to_numpy(r.GetOutput().GetPoints().GetData())[:, :2]
    if len(points) != n or abs(points - x).max() > 1e-12:
        sys.exit("flow_spectrum: the steady state is not on these nodes (geometry, seed)")
    v = vtk_to_numpy(r.GetOutput().GetPointData().GetArray("velocity"))
    u0, v0 = v[:, 0], v[:, 1]

    ops = mf.operators(nodes, "rbf-fd", ["dx", "dy", "laplacian"], rbf_fd_degree=a.rbf_fd_degree)
    dx, dy, lap = (ops[k].toarray() for k in ("dx", "dy", "laplacian"))
    speed = np.hypot(u0, v0)[wall].max()
    hyper = np.diag(a.hyperviscosity * speed * h**3 * ~wall) @ lap @ lap
    adv = -(np.diag(u0) @ dx + np.diag(v0) @ dy) + a.nu * lap - hyper
    f = np.block([[adv - np.diag(dx @ u0), -np.diag(dy @ u0)],
                  [-np.diag(dx @ v0), adv - np.diag(dy @ v0)]])
    fixed = np.concatenate([wall, wall])
    f[fixed, :] = 0.0
    f[:, fixed] = 0.0
    keep_g = np.diag((~wall).astype(float))
    amat = dx @ keep_g @ dx + dy @ keep_g @ dy
    for i in np.where(wall)[0]:
        amat[i] = normal[i, 0] * dx[i] + normal[i, 1] * dy[i]
    for i in np.where(outflow)[0]:
        amat[i] = 0.0
        amat[i, i] = 1.0
    d = np.hstack([dx, dy])
    d[wall | outflow, :] = 0.0
    grad = np.vstack([keep_g @ dx, keep_g @ dy])
    m = (np.eye(2 * n) - grad @ la.solve(amat, d)) @ f
    keep = ~fixed
    m, f = m[keep][:, keep], f[keep][:, keep]
    w, vecs = la.eig(m)
    wf = la.eigvals(f)
    rows = np.where(keep)[0]
    print(f"{n} nodes, {len(rows)} velocity unknowns, hyperviscosity {a.hyperviscosity}, U {speed:.3g}")
    for k in np.argsort(-w.real)[:6]:
        j = rows[np.argmax(np.abs(vecs[:, k]))] % n
        print(f"  lambda {w[k].real:+.4g} {w[k].imag:+.4g}i  peaks at node {j} ({x[j, 0]:.4f}, {x[j, 1]:.4f}), h {h[j]:.3g}")
    print(f"largest |lambda|: M {abs(w).max():.4g}, F {abs(wf).max():.4g}; F's rightmost real part {wf.real.max():.4g}")
    for dt in a.steps:
        z = dt * w
        amp = np.abs(1 + z + z**2 / 2 + z**3 / 6).max()
        print(f"  SSP-RK3 at dt {dt:.3g}: the largest amplification per step {amp:.6f}")


if __name__ == "__main__":
    main()
