"""The peer of benchmarks/dfg_vs_openfoam.sh: the DFG benchmark 2D-1 (Schäfer & Turek 1996; channel
[0, 2.2] x [0, 0.41], cylinder of diameter 0.1 at (0.2, 0.2), parabolic inflow of peak 0.3,
nu = 1e-3) as an OpenFOAM case for simpleFoam (laminar, steady SIMPLEC, second-order Gauss linear):
a blockMesh O-grid around the cylinder (four blocks between the cylinder and the square
[0.05, 0.35]^2, cells graded towards the cylinder) and eight rectangular blocks filling the
channel, one cell thick (empty front and back).

  dfg_openfoam.py case DIR N     writes the case for N cells along each quarter of the cylinder
  dfg_openfoam.py inlet DIR      sets the parabolic inflow on the inlet's face centres (0/C)
  dfg_openfoam.py eval DIR       prints c_D, c_L (forceCoeffs) and p(0.15, 0.2) - p(0.25, 0.2)
                                 (the cylinder's face pressures interpolated in angle)
"""
import math
import os
import re
import sys

CENTRE, RADIUS, LENGTH, HEIGHT, PEAK, NU, DEPTH = (0.2, 0.2), 0.05, 2.2, 0.41, 0.3, 1e-3, 0.01
HEADER = "FoamFile {{ version 2.0; format ascii; class {cls}; object {obj}; }}\n"


def _points():
    c = RADIUS / math.sqrt(2.0)
    x0, y0 = CENTRE
    return {
        "P0": (x0 - c, y0 - c), "P1": (x0 + c, y0 - c), "P2": (x0 + c, y0 + c), "P3": (x0 - c, y0 + c),
        "S0": (0.05, 0.05), "S1": (0.35, 0.05), "S2": (0.35, 0.35), "S3": (0.05, 0.35),
        "L0": (0.0, 0.0), "L1": (0.0, 0.05), "L2": (0.0, 0.35), "L3": (0.0, HEIGHT),
        "B0": (0.05, 0.0), "B1": (0.35, 0.0), "T0": (0.05, HEIGHT), "T1": (0.35, HEIGHT),
        "R0": (LENGTH, 0.0), "R1": (LENGTH, 0.05), "R2": (LENGTH, 0.35), "R3": (LENGTH, HEIGHT),
    }


def block_mesh(n):
    """blockMeshDict for n cells along each quarter of the cylinder (and each side of the square)."""
    pts = _points()
    names = list(pts)
    index = {name: k for k, name in enumerate(names)}
    m = n  # radial cells between the square and the cylinder
    side = lambda length: max(2, round(n * length / 0.3))
    nl, nb, nt, nd = side(0.05), side(0.05), side(HEIGHT - 0.35), max(4, round(2.5 * n))
    radial, downstream = 0.2, 6.0  # last / first cell: fine at the cylinder, coarse downstream
    # quads (a, b, c, d): a -> b the first direction, a -> d the second, counter-clockwise
    blocks = [
        (("S0", "S1", "P1", "P0"), (n, m), (1, radial)), (("S1", "S2", "P2", "P1"), (n, m), (1, radial)),
        (("S2", "S3", "P3", "P2"), (n, m), (1, radial)), (("S3", "S0", "P0", "P3"), (n, m), (1, radial)),
        (("L0", "B0", "S0", "L1"), (nl, nb), (1, 1)), (("L1", "S0", "S3", "L2"), (nl, n), (1, 1)),
        (("L2", "S3", "T0", "L3"), (nl, nt), (1, 1)), (("B0", "B1", "S1", "S0"), (n, nb), (1, 1)),
        (("S3", "S2", "T1", "T0"), (n, nt), (1, 1)), (("B1", "R0", "R1", "S1"), (nd, nb), (downstream, 1)),
        (("S1", "R1", "R2", "S2"), (nd, n), (downstream, 1)), (("S2", "R2", "R3", "T1"), (nd, nt), (downstream, 1)),
    ]
    v = lambda name, layer: index[name] + layer * len(names)
    out = [HEADER.format(cls="dictionary", obj="blockMeshDict"), "scale 1;\nvertices\n(\n"]
    for layer in (0, 1):
        for name in names:
            x, y = pts[name]
            out.append(f"    ({x:.12g} {y:.12g} {layer * DEPTH:g})\n")
    out.append(");\nblocks\n(\n")
    patches = {"inlet": [], "outlet": [], "wall": [], "cylinder": [], "frontAndBack": []}
    on = lambda p, q, f: f(pts[p]) and f(pts[q])
    on_circle = lambda p: abs(math.hypot(pts[p][0] - CENTRE[0], pts[p][1] - CENTRE[1]) - RADIUS) < 1e-12
    for quad, (n1, n2), (g1, g2) in blocks:
        ids = [v(q, 0) for q in quad] + [v(q, 1) for q in quad]
        out.append(f"    hex ({' '.join(map(str, ids))}) ({n1} {n2} 1) simpleGrading ({g1} {g2} 1)\n")
        patches["frontAndBack"].append([v(q, 0) for q in reversed(quad)])
        patches["frontAndBack"].append([v(q, 1) for q in quad])
        for a, b in zip(quad, quad[1:] + quad[:1]):
            face = [v(a, 0), v(b, 0), v(b, 1), v(a, 1)]
            if on(a, b, lambda p: p[0] == 0.0):
                patches["inlet"].append(face)
            elif on(a, b, lambda p: p[0] == LENGTH):
                patches["outlet"].append(face)
            elif on(a, b, lambda p: p[1] == 0.0) or on(a, b, lambda p: p[1] == HEIGHT):
                patches["wall"].append(face)
            elif on_circle(a) and on_circle(b):
                patches["cylinder"].append(face)
    out.append(");\nedges\n(\n")
    for a, b in (("P0", "P1"), ("P1", "P2"), ("P2", "P3"), ("P3", "P0")):
        ang = 0.5 * (math.atan2(pts[a][1] - CENTRE[1], pts[a][0] - CENTRE[0]) +
                     math.atan2(pts[b][1] - CENTRE[1], pts[b][0] - CENTRE[0]))
        if a == "P3":  # 135 and -135 degrees: the arc through 180
            ang = math.pi
        mx, my = CENTRE[0] + RADIUS * math.cos(ang), CENTRE[1] + RADIUS * math.sin(ang)
        for layer in (0, 1):
            out.append(f"    arc {v(a, layer)} {v(b, layer)} ({mx:.12g} {my:.12g} {layer * DEPTH:g})\n")
    out.append(");\nboundary\n(\n")
    kinds = {"inlet": "patch", "outlet": "patch", "wall": "wall", "cylinder": "wall", "frontAndBack": "empty"}
    for name, faces in patches.items():
        out.append(f"    {name} {{ type {kinds[name]}; faces (\n")
        out.extend(f"        ({' '.join(map(str, f))})\n" for f in faces)
        out.append("    ); }\n")
    out.append(");\nmergePatchPairs ();\n")
    return "".join(out)


def write_case(d, n):
    for sub in ("0", "constant", "system"):
        os.makedirs(os.path.join(d, sub), exist_ok=True)
    files = {
        "system/blockMeshDict": block_mesh(n),
        "constant/transportProperties": HEADER.format(cls="dictionary", obj="transportProperties") +
        f"transportModel Newtonian;\nnu {NU};\n",
        "constant/turbulenceProperties": HEADER.format(cls="dictionary", obj="turbulenceProperties") +
        "simulationType laminar;\n",
        "system/controlDict": HEADER.format(cls="dictionary", obj="controlDict") + f"""application simpleFoam;
startFrom startTime; startTime 0; stopAt endTime; endTime 20000; deltaT 1;
writeControl timeStep; writeInterval 20000; purgeWrite 0; writeFormat ascii; writePrecision 12;
writeCompression off; timeFormat general; timePrecision 6; runTimeModifiable false;
functions
{{
    forceCoeffs1
    {{
        type forceCoeffs; libs (forces); writeControl timeStep; writeInterval 1; log false;
        patches (cylinder); rho rhoInf; rhoInf 1; liftDir (0 1 0); dragDir (1 0 0);
        CofR ({CENTRE[0]} {CENTRE[1]} 0); pitchAxis (0 0 1); magUInf 0.2; lRef 0.1; Aref {0.1 * DEPTH};
    }}
}}
""",
        "system/fvSchemes": HEADER.format(cls="dictionary", obj="fvSchemes") + """ddtSchemes { default steadyState; }
gradSchemes { default Gauss linear; }
divSchemes { default none; div(phi,U) bounded Gauss linear; div((nuEff*dev2(T(grad(U))))) Gauss linear; }
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
""",
        "system/fvSolution": HEADER.format(cls="dictionary", obj="fvSolution") + """solvers
{
    p { solver GAMG; tolerance 1e-10; relTol 0.05; smoother GaussSeidel; }
    U { solver smoothSolver; smoother symGaussSeidel; tolerance 1e-10; relTol 0.1; }
}
SIMPLE { nNonOrthogonalCorrectors 1; consistent yes; residualControl { p 1e-7; U 1e-8; } }
relaxationFactors { equations { U 0.9; ".*" 0.9; } }
""",
        "0/p": HEADER.format(cls="volScalarField", obj="p") + """dimensions [0 2 -2 0 0 0 0];
internalField uniform 0;
boundaryField
{
    inlet { type zeroGradient; }
    outlet { type fixedValue; value uniform 0; }
    wall { type zeroGradient; }
    cylinder { type zeroGradient; }
    frontAndBack { type empty; }
}
""",
        "0/U": _velocity_file("uniform (0 0 0)"),
    }
    for name, text in files.items():
        with open(os.path.join(d, name), "w") as f:
            f.write(text)


def _velocity_file(inlet_value):
    return HEADER.format(cls="volVectorField", obj="U") + f"""dimensions [0 1 -1 0 0 0 0];
internalField uniform (0 0 0);
boundaryField
{{
    inlet {{ type fixedValue; value {inlet_value}; }}
    outlet {{ type zeroGradient; }}
    wall {{ type noSlip; }}
    cylinder {{ type noSlip; }}
    frontAndBack {{ type empty; }}
}}
"""


def _patch_vectors(path, patch):
    """The vectors of a patch's value list in an OpenFOAM ASCII field file."""
    text = open(path).read()
    block = text[text.index(patch, text.index("boundaryField")):]
    m = re.search(r"value\s+nonuniform\s+List<vector>\s*(\d+)\s*\(", block)
    count, start = int(m.group(1)), m.end()
    vals = re.findall(r"\(([^()]+)\)", block[start:])[:count]
    return [tuple(float(c) for c in v.split()) for v in vals]


def _internal(path, kind):
    """The internalField list (kind scalar or vector) of an OpenFOAM ASCII field file."""
    text = open(path).read()
    m = re.search(r"internalField\s+nonuniform\s+List<%s>\s*(\d+)\s*\(" % kind, text)
    count, start = int(m.group(1)), m.end()
    if kind == "scalar":
        return [float(x) for x in text[start:text.index(")", start)].split()[:count]]
    vals = re.findall(r"\(([^()]+)\)", text[start:])[:count]
    return [tuple(float(c) for c in v.split()) for v in vals]


def set_inlet(d):
    centres = _patch_vectors(os.path.join(d, "0", "C"), "inlet")
    u = [4.0 * PEAK * y * (HEIGHT - y) / HEIGHT**2 for _, y, _ in centres]
    values = "nonuniform List<vector> %d (%s)" % (len(u), " ".join(f"({x:.12g} 0 0)" for x in u))
    with open(os.path.join(d, "0", "U"), "w") as f:
        f.write(_velocity_file(values))


def evaluate(d):
    last = max((t for t in os.listdir(d) if re.fullmatch(r"[0-9.]+", t) and t != "0"), key=float)
    coeffs = None
    for root, _, files in os.walk(os.path.join(d, "postProcessing", "forceCoeffs1")):
        for name in files:
            if name.endswith(".dat"):
                coeffs = os.path.join(root, name)
    lines = open(coeffs).read().splitlines()
    header = [l for l in lines if l.startswith("#") and "Cd" in l][-1].lstrip("#").split()
    row = [l for l in lines if l and not l.startswith("#")][-1].split()
    cd, cl = float(row[header.index("Cd")]), float(row[header.index("Cl")])
    # The cylinder's face pressures: with zeroGradient those of the first cells around it, whose
    # centres lie within 1.5 times the nearest one's distance from the wall.
    centres = _internal(os.path.join(d, "0", "C"), "vector")
    pressure = _internal(os.path.join(d, last, "p"), "scalar")
    gap = [math.hypot(x - CENTRE[0], y - CENTRE[1]) - RADIUS for x, y, _ in centres]
    nearest = min(gap)
    first = [k for k, g in enumerate(gap) if g < 1.5 * nearest]
    ang = [math.atan2(centres[k][1] - CENTRE[1], centres[k][0] - CENTRE[0]) for k in first]
    p = [pressure[k] for k in first]

    def p_at(theta):  # linear in angle between the two nearest first-layer cells
        off = [(a - theta + math.pi) % (2 * math.pi) - math.pi for a in ang]
        a = min(range(len(off)), key=lambda k: abs(off[k]))
        side = [k for k in range(len(off)) if off[k] * off[a] < 0]
        if off[a] == 0 or not side:
            return p[a]
        b = min(side, key=lambda k: abs(off[k]))
        return p[a] + (p[b] - p[a]) * (0 - off[a]) / (off[b] - off[a])

    print(f"c_d {cd:.6f} c_l {cl:.6f} delta_p {p_at(math.pi) - p_at(0.0):.6f} cells {len(centres)} "
          f"iterations {last}")


if __name__ == "__main__":
    if len(sys.argv) >= 3 and sys.argv[1] == "case":
        write_case(sys.argv[2], int(sys.argv[3]))
    elif len(sys.argv) == 3 and sys.argv[1] == "inlet":
        set_inlet(sys.argv[2])
    elif len(sys.argv) == 3 and sys.argv[1] == "eval":
        evaluate(sys.argv[2])
    else:
        sys.exit(__doc__)
