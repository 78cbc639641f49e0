"""The flow cases on a user's geometry: the DFG benchmark 2D-1 (Schäfer & Turek 1996, steady flow
around a cylinder at Re 20) with `meshfree flow` on examples/geometry/dfg2d_re20.toml, on the
generated nodes of two spacings and through the solve -> estimate -> refine cycles, against the
benchmark's converged reference values (John & Matthies 2001; Schäfer & Turek's 1996 interval for
the recirculation length). Returns (checks, figure files, a paragraph for results.md)."""
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from runner import Check  # noqa: E402
from tables import ROOT, read_csv, read_summary  # noqa: E402

# The converged values of 2D-1 and the 1996 interval of the recirculation length.
REFERENCE = {"c_d": 5.57953523384, "c_l": 0.010618937712, "delta_p": 0.11752016697}
L_A_INTERVAL = (0.0842, 0.0852)
GEOMETRY = os.path.join(ROOT, "examples", "geometry", "dfg2d_re20.toml")
MEASURE = ["--force-part", "cylinder", "--reference-speed", "0.2", "--reference-length", "0.1",
           "--probes", "0.15,0.2,0.25,0.2", "--wake-axis", "0.25,0.2,2.2,0.2"]


def _spacing_copy(out, h, h_cylinder, geometry=GEOMETRY):
    """The geometry file (spacing 0.02, 0.003 on the cylinder) with the spacing h (h_cylinder on
    the cylinder), written beside the runs."""
    os.makedirs(out, exist_ok=True)
    path = os.path.join(out, os.path.basename(geometry).replace(".toml", f"_h{h}.toml"))
    text = open(geometry).read().replace("\nh = 0.02\n", f"\nh = {h}\n").replace("\nh = 0.003\n", f"\nh = {h_cylinder}\n")
    with open(path, "w") as f:
        f.write(text)
    return path


def _vorticity(vtu):
    """The points and the vorticity of a flow frame."""
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
    r = vtk.vtkXMLUnstructuredGridReader()
    r.SetFileName(vtu)
    r.Update()
    return (vtk_to_numpy(r.GetOutput().GetPoints().GetData()),
            vtk_to_numpy(r.GetOutput().GetPointData().GetArray("vorticity")))


def _save(fig, figdir, name):
    """The figure laid out and written to figdir/name (returns its path)."""
    fig.tight_layout()
    path = os.path.join(figdir, name)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def _errors(m):
    return {k: m[k] / v - 1.0 for k, v in REFERENCE.items()}


def _flow_figure(adaptive_dir, last_cycle, uniform, cycles, figdir):
    """Left: |c_D error| against nodes, generated and refined; right: the refined nodes around
    the cylinder, coloured by the vorticity."""
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    ax = axes[0]
    if uniform:
        ax.loglog([n for n, _ in uniform], [abs(e) for _, e in uniform], "s-", label="generated nodes (the graded fill)")
    ax.loglog(cycles["nodes"], [abs(c / REFERENCE["c_d"] - 1) for c in cycles["c_d"]], "o-", label="refinement cycles")
    ax.axhline(1e-3, color="k", lw=0.8, ls="--", label="0.1 %")
    ax.set_xlabel("nodes")
    ax.set_ylabel("|c_D / c_D,ref - 1|")
    ax.set_title("DFG 2D-1: drag coefficient")
    ax.legend(fontsize=7)
    x, w = _vorticity(os.path.join(adaptive_dir, f"flow_{last_cycle:04d}.vtu"))
    near = (x[:, 0] < 0.7)
    ax = axes[1]
    sc = ax.scatter(x[near, 0], x[near, 1], c=np.clip(w[near], -30, 30), s=1.5, cmap="RdBu_r")
    ax.set_aspect("equal")
    ax.set_xlim(0.0, 0.7)
    ax.set_ylim(0.0, 0.41)
    ax.set_title(f"cycle {last_cycle}: {len(x)} nodes (x < 0.7 shown), vorticity")
    fig.colorbar(sc, ax=ax, shrink=0.7)
    return _save(fig, figdir, "dfg2d1.png")


def dfg2d1(r, figdir):
    """DFG 2D-1: c_D, c_L, delta p and L_a on generated and adaptively refined nodes."""
    spacings = [(0.02, 0.003)] if r.quick else [(0.02, 0.003), (0.01, 0.002), (0.007, 0.0015)]
    cycles_wanted = 2 if r.quick else 4
    uniform_dirs = []
    for h, hc in spacings:
        g = GEOMETRY if h == 0.02 else _spacing_copy(r.out, h, hc)
        d = r.run(f"dfg2d1_uniform_h{h}", ["flow", "--geometry", g] + MEASURE + ["--no-vtk"], cost=0.5 / h)
        uniform_dirs.append((h, d))
    a = r.run(f"dfg2d1_adaptive_{cycles_wanted}cycles",
              ["flow", "--geometry", GEOMETRY] + MEASURE + ["--adapt-cycles", str(cycles_wanted)], cost=10)
    checks, uniform, lines = [], [], []
    for h, d in uniform_dirs:
        if d is None:
            checks.append(Check("dfg2d1", f"uniform h {h} run", float("nan"), 0.0))
            continue
        m = read_summary(d)["metrics"]
        e = _errors(m)
        uniform.append((m["nodes"], e["c_d"]))
        lines.append(f"generated nodes, h = {h}: {m['nodes']} nodes, c_D {m['c_d']:.5f} ({e['c_d']:+.2%}), "
                     f"c_L {m['c_l']:.5f}, delta p {m['delta_p']:.5f} ({e['delta_p']:+.2%}), L_a {m['l_a']:.5f}.")
    if uniform_dirs[-1][1] is not None:
        m = read_summary(uniform_dirs[-1][1])["metrics"]
        h = uniform_dirs[-1][0]
        # The bars hold for the finest spacing of the full run (--quick has only the coarsest).
        quick = r.quick
        checks.append(Check("dfg2d1", f"uniform_h{h} |c_D error|", abs(_errors(m)["c_d"]), None if quick else 5e-3,
                            "<=", "converged reference (John & Matthies 2001)"))
        checks.append(Check("dfg2d1", f"uniform_h{h} |L_a - 0.0847|", abs(m["l_a"] - 0.0847),
                            None if quick else 5e-4, "<=", "Schäfer & Turek 1996 interval"))
    if a is None:
        checks.append(Check("dfg2d1", "adaptive run", float("nan"), 0.0))
        return checks, [], " ".join(lines)
    s = read_summary(a)
    m = s["metrics"]
    e = _errors(m)
    cycles = read_csv(os.path.join(a, "cycles.csv"))
    checks.append(Check("dfg2d1", f"adaptive ({m['nodes']} nodes) |c_D error|", abs(e["c_d"]), 1e-3, "<=",
                        "converged reference (John & Matthies 2001)"))
    checks.append(Check("dfg2d1", f"adaptive ({m['nodes']} nodes) |delta p error| (target 0.1 %)", abs(e["delta_p"]), None))
    checks.append(Check("dfg2d1", f"adaptive ({m['nodes']} nodes) |c_L error| (target 2 %)", abs(e["c_l"]), None))
    lines.append(f"refinement cycles: nodes {', '.join(str(int(n)) for n in cycles['nodes'])}; c_D "
                 f"{', '.join(f'{c:.5f}' for c in cycles['c_d'])}; last c_L {m['c_l']:.5f}, delta p "
                 f"{m['delta_p']:.5f} ({e['delta_p']:+.2%}), L_a {m['l_a']:.5f}; {s['timings']['total']:.1f} s.")
    figure = _flow_figure(a, int(cycles["cycle"][-1]), uniform, cycles, figdir)
    text = ("DFG benchmark 2D-1 (Re 20, RBF-FD degree 3, the pressure smoothing's defaults): " + " ".join(lines) +
            f" Reference c_D {REFERENCE['c_d']}, c_L {REFERENCE['c_l']}, delta p {REFERENCE['delta_p']}, "
            f"L_a in [{L_A_INTERVAL[0]}, {L_A_INTERVAL[1]}].")
    return checks, [figure], text


# DFG 2D-2 (Re 100): the 1996 intervals of the largest drag and lift coefficients and of the
# Strouhal number.
INTERVALS_2D2 = {"c_d_max": (3.22, 3.24), "c_l_max": (0.99, 1.01), "st": (0.295, 0.305)}
GEOMETRY_2D2 = os.path.join(ROOT, "examples", "geometry", "dfg2d_re100.toml")


def _shedding_figure(run_dir, figdir):
    """Left: c_D and c_L against time (forces.csv); right: the last frame's vorticity."""
    f = read_csv(os.path.join(run_dir, "forces.csv"))
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    ax = axes[0]
    t = np.asarray(f["t"])
    ax.plot(t[t > 0.05], np.asarray(f["c_d"])[t > 0.05], lw=0.8, label="c_D")
    ax.plot(t[t > 0.05], np.asarray(f["c_l"])[t > 0.05], lw=0.8, label="c_L")
    ax.axhspan(*INTERVALS_2D2["c_d_max"], color="C0", alpha=0.3, label="c_D max, 1996 interval")
    ax.axhspan(*INTERVALS_2D2["c_l_max"], color="C1", alpha=0.3, label="c_L max, 1996 interval")
    ax.set_xlabel("t")
    ax.set_title("DFG 2D-2: forces on the cylinder")
    ax.legend(fontsize=7)
    frames = sorted(p for p in os.listdir(run_dir) if p.startswith("flow_") and p.endswith(".vtu"))
    x, w = _vorticity(os.path.join(run_dir, frames[-1]))
    ax = axes[1]
    sc = ax.scatter(x[:, 0], x[:, 1], c=np.clip(w, -60, 60), s=1.0, cmap="RdBu_r")
    ax.set_aspect("equal")
    ax.set_title(f"t = {t[-1]:.2f}: vorticity on the {len(x)} nodes")
    fig.colorbar(sc, ax=ax, shrink=0.5)
    return _save(fig, figdir, "dfg2d2.png")


def dfg2d2(r, figdir):
    """DFG 2D-2: the shedding figures of the unsteady march (IMEX ARS(3,4,3), the default) on the
    generated nodes, and (full runs) on two finer spacings: their convergence in the nodes."""
    t_end = 3 if r.quick else 8
    spacings = [(0.02, 0.003)] if r.quick else [(0.02, 0.003), (0.01, 0.002), (0.007, 0.0015)]
    runs = []
    for h, hc in spacings:
        g = GEOMETRY_2D2 if h == 0.02 else _spacing_copy(r.out, h, hc, GEOMETRY_2D2)
        name = f"dfg2d2_coarse_t{t_end}" if h == 0.02 else f"dfg2d2_h{h}_t{t_end}"
        runs.append((h, r.run(name, ["flow", "--geometry", g, "--force-part", "cylinder", "--reference-speed", "1",
                                     "--reference-length", "0.1", "--probes", "0.15,0.2,0.25,0.2", "--t-end", str(t_end),
                                     "--measure-from", str(t_end - 3), "--frames", "1"],
                              cost=8 * t_end * (0.02 / h) ** 3)))
    checks, lines, figure = [], [], []
    for h, d in runs:
        if d is None:
            checks.append(Check("dfg2d2", f"run h {h}", float("nan"), 0.0))
            continue
        s = read_summary(d)
        m = s["metrics"]
        checks.append(Check("dfg2d2", f"h {h}: the march's last max |D.u| (non-wall, non-outflow nodes)",
                            m["max_divergence"], 1e-8))
        for key, (lo, hi) in INTERVALS_2D2.items():
            v = m[key] if m[key] is not None else float("nan")
            met = "in it" if lo <= v <= hi else "target, not met"
            checks.append(Check("dfg2d2", f"{key} on {m['nodes']} nodes (1996 interval {lo}-{hi}: {met})", v, None))
        lines.append(f"{m['nodes']} nodes (h {h}): {m['steps']} steps of {m['dt']:.3g}, c_D max {m['c_d_max']:.4f}, "
                     f"c_L max {m['c_l_max']:.4f}, St {m['st'] if m['st'] is None else round(m['st'], 4)} "
                     f"({m['lift_periods']} lift periods, amplitude drift {m['amplitude_drift']:.2g}, "
                     f"{'settled' if m['settled'] else 'not settled'}), {s['timings']['total']:.0f} s")
        if not figure:
            figure = [_shedding_figure(d, figdir)]
    text = (f"DFG benchmark 2D-2 (Re 100, the projection march with IMEX ARS(3,4,3) and hyperviscosity 1/16, "
            f"RBF-FD degree 3) to t = {t_end}, figures over t >= {t_end - 3}: " + "; ".join(lines) +
            ". The 1996 intervals: c_D max 3.22-3.24, c_L max 0.99-1.01, St 0.295-0.305 "
            "(docs/geometry.md, The unsteady flow).")
    return checks, figure, text
