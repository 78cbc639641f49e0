"""Checks of `meshfree nodes` output for the CLI tests: the summary's quality figures against the
fill's invariants and the bounds the node-generation papers report, the boundary parts' node
counts against the arc-length rule, and the VTK cells against the domain.
Usage: nodes_check.py OUT dfg2d   (the DFG channel of examples/geometry/dfg2d.toml)
       nodes_check.py OUT keyhole (examples/geometry/keyhole.toml)
       nodes_check.py OUT sphere_in_box (examples/geometry/sphere_in_box.toml)
       nodes_check.py OUT wedge_in_box (examples/geometry/wedge_in_box.toml, an STL body)"""
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(__file__))
import vtu_fields  # noqa: E402


def fail(message):
    print(f"nodes_check: {message}")
    sys.exit(1)


def check_quality(summary, parts):
    if summary["status"] != "ok":
        fail(f"status {summary['status']}")
    m = summary["metrics"]
    # The fill keeps every interior node zeta h (zeta = 1 - 1e-10) from all nodes before it.
    if m["min_interior_separation_over_h"] < 1 - 1e-9:
        fail(f"interior separation {m['min_interior_separation_over_h']} h below the fill's zeta")
    # Where two primitives' boundaries meet, their nodes are kept h/2 apart.
    if m["min_separation_over_h"] < 0.5:
        fail(f"separation {m['min_separation_over_h']} h below h/2")
    # A Poisson-disk fill with 15 candidates leaves no hole much wider than h (Slak & Kosec
    # report empty balls of about 1.1 h); a hole the front missed would be several h.
    if not 0.9 < m["largest_empty_ball_over_h"] < 1.3:
        fail(f"largest empty ball {m['largest_empty_ball_over_h']} h")
    if sorted(m["boundary_parts"]) != sorted(parts):
        fail(f"parts {sorted(m['boundary_parts'])}, not {sorted(parts)}")
    for method in ("rbf-fd", "gsph"):
        share = m["stencils"][method]["accepted_without_widening"]
        if not 0.5 < share <= 1.0:
            fail(f"{method} accepted share {share}")
    return m


def polygon_area(points):
    return 0.5 * abs(sum(p[0] * q[1] - q[0] * p[1] for p, q in zip(points, points[1:] + points[:1])))


def check_dfg(out):
    m = check_quality(json.load(open(os.path.join(out, "summary.json"))), ["inlet", "outlet", "wall", "cylinder"])
    # The cylinder (radius 0.05 at h = 0.004): round(2 pi r / h) = 79 nodes; the inlet and outlet
    # (0.41 at h = 0.02) 21 segments, their corner nodes the wall's.
    if m["boundary_parts"]["cylinder"] != round(2 * math.pi * 0.05 / 0.004):
        fail(f"cylinder nodes {m['boundary_parts']['cylinder']}")
    for side in ("inlet", "outlet"):
        if m["boundary_parts"][side] != math.floor(0.41 / 0.02 + 0.5) - 1:
            fail(f"{side} nodes {m['boundary_parts'][side]}")
    vtu = os.path.join(out, "nodes_0000.vtu")
    f = vtu_fields.fields(vtu)
    cylinder = [p for p, part, kind in zip(f["Points"], f["part"], f["boundary_kind"]) if part == 3]
    for p in cylinder:
        if abs(math.hypot(p[0] - 0.2, p[1] - 0.2) - 0.05) > 1e-12:
            fail(f"cylinder node {p} off the circle")
    cylinder.sort(key=lambda p: math.atan2(p[1] - 0.2, p[0] - 0.2))
    cells = vtu_fields.cells(vtu)
    for c in cells:
        x = sum(p[0] for p in c) / 3
        y = sum(p[1] for p in c) / 3
        if math.hypot(x - 0.2, y - 0.2) < 0.05:
            fail(f"a cell inside the cylinder at ({x}, {y})")
    # The cells tile the channel without the polygon of the cylinder's nodes.
    area = sum(vtu_fields.measure(c) for c in cells)
    expected = 2.2 * 0.41 - polygon_area(cylinder)
    if min(vtu_fields.measure(c) for c in cells) <= 0 or abs(area - expected) > 1e-12:
        fail(f"the cells measure {area!r}, the channel without the cylinder's polygon {expected!r}")
    print(f"nodes_check: dfg2d ok, {m['nodes']} nodes, {len(cells)} cells of area {area:.12f}")


def check_sphere_in_box(out):
    m = check_quality(json.load(open(os.path.join(out, "summary.json"))), ["inlet", "outlet", "wall", "sphere"])
    vtu = os.path.join(out, "nodes_0000.vtu")
    f = vtu_fields.fields(vtu)
    c, r = (0.5, 0.25, 0.25), 0.1
    sphere = 0
    for p, part, n in zip(f["Points"], f["part"], f["normal"]):
        if part != 3:
            continue
        sphere += 1
        radial = [(p[k] - c[k]) / r for k in range(3)]
        if abs(math.dist(p, c) - r) > 1e-12 or max(abs(n[k] + radial[k]) for k in range(3)) > 1e-12:
            fail(f"sphere node {p} off the sphere or its normal {n} not into it")
    if sphere != m["boundary_parts"]["sphere"] or sphere < 200:
        fail(f"{sphere} sphere nodes")
    cells = vtu_fields.cells(vtu)
    volume = sum(abs(vtu_fields.measure(t)) for t in cells)
    for t in cells:
        if math.dist([sum(p[k] for p in t) / 4 for k in range(3)], c) < r:
            fail("a cell inside the sphere")
    # The box without the sphere, less what the polyhedron of its nodes leaves of it.
    expected = 2.0 * 0.5 * 0.5 - 4 / 3 * math.pi * r ** 3
    if abs(volume - expected) > 0.05 * 4 / 3 * math.pi * r ** 3:
        fail(f"the cells measure {volume}, the domain {expected}")
    print(f"nodes_check: sphere_in_box ok, {m['nodes']} nodes, {len(cells)} cells of volume {volume:.6f}")


def check_keyhole(out):
    check_quality(json.load(open(os.path.join(out, "summary.json"))),
                  ["bottom", "right", "notch", "top", "left", "round", "hole"])
    print("nodes_check: keyhole ok")


def check_wedge_in_box(out):
    check_quality(json.load(open(os.path.join(out, "summary.json"))), ["inlet", "outlet", "wall", "wedge"])
    print("nodes_check: wedge_in_box ok")


if __name__ == "__main__":
    {"dfg2d": check_dfg, "keyhole": check_keyhole, "sphere_in_box": check_sphere_in_box,
     "wedge_in_box": check_wedge_in_box}[sys.argv[2]](sys.argv[1])
