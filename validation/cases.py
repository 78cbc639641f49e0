"""The validation cases of SPEC §6: what each runs (paper sizes, or reduced with --quick), what it
checks against which exact solution or published table, and the figure it draws beside the
published data. Each case function returns (checks, figure files, a paragraph for results.md)."""
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from flow_cases import dfg2d1, dfg2d2  # noqa: E402
from grad_h_study import grad_h_study  # noqa: E402
from runner import Check  # noqa: E402
from tables import read_csv, read_summary, reference, select  # noqa: E402


def _save(fig, figdir, name):
    path = os.path.join(figdir, name)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def _by_run(checks):
    """The checks' figures for a caption: "<run> <value>, ..." (the run is the check's first word)."""
    return ", ".join(f"{c.what.split()[0]} {c.value:.2e}" for c in checks)


def derivative_study(r, figdir):
    """Figure 1: errors of du/dx of sin(x)cos(y^2) against h; convergence orders."""
    n = "11,21,41" if r.quick else "11,21,41,81"
    d = r.run("fig1_derivatives", ["derivative-study", "--n", n, "--no-vtk"])
    if d is None:
        return [Check("derivatives", "run", float("nan"), 0.0)], [], ""
    s = read_summary(d)
    order = s["metrics"]["observed_order"]
    checks = []
    # GSPH is second order for the gradient (exact on quadratics), RBF-FD third (cubic
    # polynomials); the paper's MQ-RBF saturates (SPEC §4), so its order is reported only.
    bars = {"gsph-W3": 1.8, "gsph-W4": 1.8, "gsph-W5": 1.8, "rbf-fd": 2.7, "rbf-2dx": None, "rbf-3dx": None}
    for m, bar in bars.items():
        checks.append(Check("derivatives", f"{m} order of max interior du/dx error", order[m]["dx_max_interior"],
                            bar, ">=", "exact derivative"))
    e = read_csv(os.path.join(d, "errors.csv"))
    fig, ax = plt.subplots(figsize=(6, 4.5))
    for m in bars:
        sel = select(e, method=m, operator="dx")
        ax.loglog(sel["h"], sel["max_interior"], "o-", label=m)
    h = sorted(set(e["h"]))
    ax.loglog(h, [0.5 * x**2 for x in h], "k--", lw=0.8, label="h^2")
    ax.loglog(h, [0.5 * x**3 for x in h], "k:", lw=0.8, label="h^3")
    ax.set_xlabel("h")
    ax.set_ylabel("max interior |du/dx error|")
    ax.set_title("Figure 1: du/dx of sin(x)cos(y^2)")
    ax.legend(fontsize=8)
    def err_at(m, h):
        sel = select(e, method=m, operator="dx", h=h)
        return sel["max_interior"][0]
    h0, h1 = max(h), min(h)
    text = ("The paper finds a 3h support a good choice for its MQ-RBF and the RBF more accurate than GSPH "
            "for this function, at more cost. Here, max interior error at h = "
            f"{h0:g} and {h1:g}: MQ-RBF 3h {err_at('rbf-3dx', h0):.2e} and {err_at('rbf-3dx', h1):.2e}, GSPH-W4 "
            f"{err_at('gsph-W4', h0):.2e} and {err_at('gsph-W4', h1):.2e}, RBF-FD {err_at('rbf-fd', h0):.2e} and "
            f"{err_at('rbf-fd', h1):.2e}. The MQ-RBF (q = 1.03, c = h, plus a constant) saturates (SPEC §4), so "
            "GSPH overtakes it as h falls; RBF-FD converges at third order. Fitted orders: " +
            ", ".join(f"{m} {order[m]['dx_max_interior']:.2f}" for m in bars) + ".")
    return checks, [_save(fig, figdir, "fig1_derivatives.png")], text


def heat(r, figdir):
    """Figure 2: temperature profiles at t = 0.08 against the series solution."""
    n = "21" if r.quick else "41"
    checks, runs = [], {}
    # rbf-fd-scattered: the general graded layout (spacing-function nodes as dense as the grid), our addition.
    for label, args in [("gsph-W4", ["--method", "gsph", "--kernel", "W4"]), ("rbf", ["--method", "rbf"]),
                        ("rbf-fd", ["--method", "rbf-fd"]),
                        ("rbf-fd-scattered", ["--method", "rbf-fd", "--layout", "scattered"])]:
        d = r.run(f"fig2_heat_{label}", ["heat", "--n", n, "--no-vtk"] + args)
        if d is None:
            checks.append(Check("heat", f"{label} run", float("nan"), 0.0))
            continue
        runs[label] = d
        err = [x for x in read_summary(d)["metrics"]["errors"] if abs(x["t"] - 0.08) < 1e-9][0]
        # The paper's MQ-RBF saturates near 6e-2 at every n (SPEC §4, README): reported, no bar.
        checks.append(Check("heat", f"{label} max interior |T - T_exact| at t = 0.08, n = {n}",
                            err["max_interior"], None if label == "rbf" else 0.01, "<=", "series solution (SPEC 6.2)"))
    fig, ax = plt.subplots(figsize=(6, 4.5))
    for k, (label, d) in enumerate(runs.items()):
        p = select(read_csv(os.path.join(d, "profiles.csv")), t=0.08, line="x=0.5")
        ax.plot(p["s"], p["T"], "o", ms=3, label=f"{label}, x = 0.5")
        if k == 0:
            ax.plot(p["s"], p["T_exact"], "k-", lw=1, label="series solution")
    ax.set_xlabel("y")
    ax.set_ylabel("T")
    ax.set_title("Figure 2: heat conduction, t = 0.08")
    ax.legend(fontsize=8)
    text = ("The paper shows GSPH and RBF profiles at t = 0.08 that look identical to Jeong et al.'s SPH. "
            "Here against the double series (Dirichlet on three sides, Neumann on y = 1), max interior error "
            "at t = 0.08: " + _by_run(checks) + ". The "
            "rbf-fd-scattered run has scattered nodes from the spacing-function layout, as dense as the grid, with "
            "decoupled Neumann rows and profiles by RBF interpolation.")
    return checks, [_save(fig, figdir, "fig2_heat.png")], text


def burgers3d(r, figdir):
    """Figures 3-4: 3D Burgers diagonal profiles and L1 error against time."""
    n = "15" if r.quick else "41"
    checks, runs = [], {}
    for nu in ["0.25", "0.05"]:
        for label, args in [("gsph-W4", ["--method", "gsph", "--kernel", "W4"]), ("rbf-fd", ["--method", "rbf-fd"])]:
            key = f"nu{nu}_{label}"
            if label == "rbf-fd" and nu == "0.25":
                # Diffusion-dominated: IMEX (diffusion implicit) takes 300 steps instead of 13,000
                # explicit ones at 41^3, about 60 s instead of 400 s, at the explicit run's L1 error.
                args = args + ["--scheme", "imex-ars343"]
            # cost: rough seconds / 30 at 41^3
            cost = (2 if nu == "0.25" else 6) if label == "rbf-fd" else 2
            d = r.run(f"fig3_burgers3d_{key}", ["burgers3d", "--n", n, "--nu", nu, "--no-vtk"] + args,
                      cost=0.5 if r.quick else cost)
            if d is None:
                checks.append(Check("burgers3d", f"{key} run", float("nan"), 0.0))
                continue
            runs[key] = d
            l1 = read_summary(d)["metrics"]["l1_error"]
            worst = max(max(x["l1_u"], x["l1_v"], x["l1_w"]) for x in l1)
            # The front spans u in [0, 1]: 1% of that in the mean over the nodes at the paper's size.
            bar = 0.03 if r.quick else 0.01
            checks.append(Check("burgers3d", f"{key} max L1 error over t <= 1.5, n = {n}", worst, bar, "<=",
                                "exact front (SPEC 6.3)"))
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for key, d in runs.items():
        p = select(read_csv(os.path.join(d, "diagonal_profiles.csv")), t=1.5)
        axes[0].plot(p["s"], p["u"], "o", ms=3, label=key)
        if key.endswith("gsph-W4"):
            axes[0].plot(p["s"], p["u_exact"], "k-", lw=1)
        l1 = read_csv(os.path.join(d, "l1_error.csv"))
        axes[1].semilogy(l1["t"][1:], l1["l1_u"][1:], label=key)
    axes[0].set_xlabel("s (x = y = z = s), t = 1.5")
    axes[0].set_ylabel("u (lines: exact)")
    axes[0].set_title("Figure 3: diagonal profiles")
    axes[1].set_xlabel("t")
    axes[1].set_ylabel("L1 error of u")
    axes[1].set_title("Figure 4: L1 error")
    for a in axes:
        a.legend(fontsize=7)
    text = ("The paper finds GSPH and RBF L1 errors similar at 41^3 for nu = 0.05. Here, against the exact "
            "travelling front, worst L1 errors over t <= 1.5: ") + _by_run(checks) + (
        ". The RBF-FD run at nu = 0.25 steps with IMEX (--scheme imex-ars343: diffusion implicit, at the "
        "advective step), the others with SSP-RK3.")
    return checks, [_save(fig, figdir, "fig3_4_burgers3d.png")], text


def poiseuille(r, figdir):
    """Figure 5: start-up Poiseuille flow against the series solution, four Reynolds numbers."""
    n = "21" if r.quick else "51"
    checks, runs = [], {}
    for re in ["0.0125", "5", "10", "100"]:
        d = r.run(f"fig5_poiseuille_re{re}", ["poiseuille", "--re", re, "--n", n, "--no-vtk"])
        if d is None:
            checks.append(Check("poiseuille", f"Re {re} run", float("nan"), 0.0))
            continue
        runs[re] = d
        m = read_summary(d)["metrics"]
        checks.append(Check("poiseuille", f"Re {re} max |u - u_exact|/u_max over the run, n = {n}",
                            m["max_relative_error_over_run"], 0.01, "<=", "series solution (SPEC 6.4)"))
    fig, axes = plt.subplots(1, len(runs), figsize=(3.2 * max(1, len(runs)), 3.5), squeeze=False)
    for ax, (re, d) in zip(axes[0], runs.items()):
        p = read_csv(os.path.join(d, "profiles.csv"))
        for t in sorted(set(p["t"]))[1::2]:
            q = select(p, t=t)
            ax.plot(q["u"], q["y"], "o", ms=2)
            ax.plot(q["u_exact"], q["y"], "k-", lw=0.8)
        ax.set_title(f"Re = {re}")
        ax.set_xlabel("u [m/s]")
    axes[0][0].set_ylabel("y [m] (lines: series)")
    text = ("The paper's GSPH and RBF match the series solution on 51^2 for all four Re, with no instability "
            "(an SPH run of Sigalotti et al. went unstable). Here, run to twice the steady time: ") + ", ".join(
        f"{c.what.split(' max')[0]} {100 * c.value:.2f}%" for c in checks) + " of u_max at worst."
    return checks, [_save(fig, figdir, "fig5_poiseuille.png")], text


def _centerline_figure(runs, figdir, name, title, tables):
    fig, axes = plt.subplots(1, 2, figsize=(10, 4.5))
    for label, d in runs.items():
        u = read_csv(os.path.join(d, "centerline_u.csv"))
        v = read_csv(os.path.join(d, "centerline_v.csv"))
        axes[0].plot(u["u"], u["y"], "-", lw=1, label=label)
        axes[1].plot(v["x"], v["v"], "-", lw=1, label=label)
    for (label, t), mk in zip(tables.items(), ["ks", "r^"]):
        axes[0].plot(t["u"], t["y"], mk, ms=4, mfc="none", label=label)
        axes[1].plot(t["x"], t["v"], mk, ms=4, mfc="none", label=label)
    axes[0].set_xlabel("u(0.5, y)")
    axes[0].set_ylabel("y")
    axes[1].set_xlabel("x")
    axes[1].set_ylabel("v(x, 0.5)")
    axes[0].set_title(title)
    for a in axes:
        a.legend(fontsize=7)
    return _save(fig, figdir, name)


def _deviation(d, source):
    for x in read_summary(d)["metrics"]["deviation"]:
        if x["source"].startswith(source):
            return max(x["max_abs_u"], x["max_abs_v"])
    return float("nan")


def _deviation_u(d, source):
    for x in read_summary(d)["metrics"]["deviation"]:
        if x["source"].startswith(source):
            return x["max_abs_u"]
    return float("nan")


def cavity(r, figdir):
    """Figures 6-7: lid-driven cavity centrelines for GSPH W3/W4/W5 and the RBFs."""
    checks, runs = [], {}
    if r.quick:
        re, n, methods = "100", "33", [("gsph-W3", ["--method", "gsph", "--kernel", "W3"]),
                                       ("rbf-fd", ["--method", "rbf-fd"])]
        tables = {"Ghia et al. 1982": reference("ghia1982_re100.csv")}
    else:
        re, n = "1000", "129"
        methods = [(f"gsph-{k}", ["--method", "gsph", "--kernel", k]) for k in ["W3", "W4", "W5"]]
        methods += [("rbf", ["--method", "rbf"]), ("rbf-fd", ["--method", "rbf-fd"])]
        tables = {"Ghia et al. 1982": reference("ghia1982_re1000.csv"),
                  "Erturk et al. 2005": reference("erturk2005_re1000.csv")}
    for label, args in methods:
        d = r.run(f"fig6_cavity_re{re}_{label}", ["cavity", "--re", re, "--n", n, "--no-vtk"] + args,
                  cost=0.5 if r.quick else {"rbf-fd": 17, "rbf": 16, "gsph-W5": 9}.get(label, 6))
        if d is None:
            checks.append(Check("cavity", f"Re {re} {label} run", float("nan"), 0.0))
            continue
        runs[label] = d
        if r.quick:
            checks.append(Check("cavity", f"Re 100 {label} max centreline deviation from Ghia, n = 33",
                                _deviation(d, "Ghia"), 0.02, "<=", "Ghia et al. (1982) Re 100"))
        else:
            bar = 0.01 if label in ("gsph-W4", "rbf-fd") else None  # the bar; others reported
            checks.append(Check("cavity", f"Re 1000 {label} max centreline deviation from Erturk, n = 129",
                                _deviation(d, "Erturk"), bar, "<=", "Erturk et al. (2005)"))
            checks.append(Check("cavity", f"Re 1000 {label} max centreline deviation from Ghia, n = 129",
                                _deviation(d, "Ghia"), None, "<=", "Ghia et al. (1982)"))
    path = _centerline_figure(runs, figdir, "fig6_7_cavity.png", f"Figures 6-7: cavity Re = {re}, {n}^2", tables)
    text = (f"The paper's GSPH (W3, W4, W5) and RBF at Re 1000 on 129^2 compare well with Ghia, Botella & Peyret "
            f"and Erturk. Here Re = {re} on {n}^2 nodes, the steady state by Newton (the march's fixed point), with the lid "
            "corners' Stokes singularity subtracted (Botella & Peyret 1998; without it the velocity jump at the "
            "corners holds RBF-FD to first order). Every GSPH kernel runs at its 2D default kappa (W3 1.1, W4 1.08 with the "
            "positive Laplacian, W5 0.9: stable under advection beside the walls, with the pressure coupled to the velocity, docs/methods.md) and the MQ-RBF with a "
            "2 dx support (at 3 dx it diverges beside a bottom corner under the march). Ghia's v differs from later spectral "
            "results by up to about 0.02, so Erturk is the bar at Re 1000.")
    return checks, [path], text


def graded_cavity(r, figdir):
    """Figure 9: the cavity on the eq-12 graded grid against the uniform grid with as many nodes.

    SPEC 6.8: case 5 with RBF on the graded grid. Full mode, Re 1000 on 129^2, for the paper's MQ-RBF
    (Figure 9's claim; uniform: Figures 6-7's 2 dx run; graded: 4 dx, since 2 dx diverges in the first
    step there and 3 dx settles 0.17 from Ghia at 65^2) and for RBF-FD (reported: 3 dx uniform, 4 dx
    graded; 4 dx diverges on the uniform grid beside the (0, 0) corner, and with 3 dx the stencils beside
    the graded grid's side walls are poor: 0.18 from Ghia at 65^2, divergence in two steps from 97^2).
    GSPH-W3 (uniform and graded at its default kappa, the graded run with the axis-stretched kernel): checked
    on u against Ghia and on both components against Erturk. The uniform runs are Figures 6-7's.
    --quick: GSPH-W3 and RBF-FD at Re 100 on 33^2, information only."""
    re, n = ("100", "33") if r.quick else ("1000", "129")
    source = "ghia1982_re100.csv" if r.quick else "ghia1982_re1000.csv"
    # (label, method arguments as in Figures 6-7, graded-only arguments, uniform cost, graded cost)
    gsph = ("gsph-W3", ["--method", "gsph", "--kernel", "W3"], [], 6, 25)
    rbf = ("rbf", ["--method", "rbf"], ["--rbf-support", "4"], 16, 55)
    rbf_fd = ("rbf-fd", ["--method", "rbf-fd"], ["--rbf-fd-support", "4"], 17, 60)
    methods = [gsph, rbf_fd] if r.quick else [gsph, rbf, rbf_fd]
    checks, runs, dev = [], {}, {}
    for method, method_args, graded_args, uniform_cost, graded_cost in methods:
        for grading in ["uniform", "chebyshev"]:
            label = f"{method} {grading}"
            if grading == "uniform":  # the same run as Figures 6-7's
                d = r.run(f"fig6_cavity_re{re}_{method}", ["cavity", "--re", re, "--n", n, "--no-vtk"] + method_args,
                          cost=0.5 if r.quick else uniform_cost)
            else:
                name = (f"fig9_cavity_re{re}_{grading}_n{n}" if method == "gsph-W3" else
                        f"fig9_cavity_re{re}_{grading}_n{n}_s4" + ("" if method == "rbf-fd" else f"_{method}"))
                # max-time: a graded run that does not settle stops (reported unsteady) instead of marching 300 L/U
                d = r.run(name, ["cavity", "--re", re, "--n", n, "--grading", grading] + method_args + graded_args
                          + ["--no-vtk"], cost=0.5 if r.quick else graded_cost)
            if d is None:
                checks.append(Check("graded cavity", f"{label} run", float("nan"), 0.0))
                continue
            runs[label] = d
            dev[label] = _deviation(d, "Ghia")
            checks.append(Check("graded cavity", f"Re {re} {label} max deviation from Ghia, n = {n}", dev[label], None,
                                "<=", "Ghia et al. (1982)"))
            if not r.quick:  # Ghia's v is up to 0.02 off the spectral results: Erturk's deviation beside it
                checks.append(Check("graded cavity", f"Re {re} {label} max deviation from Erturk, n = {n}",
                                    _deviation(d, "Erturk"), None, "<=", "Erturk et al. (2005)"))
                checks.append(Check("graded cavity", f"Re {re} {label} steady", 0.0 if read_summary(d)["metrics"]["steady"]
                                    else 1.0, 0.0, "<=", "converged steady state"))
        if method == "rbf" and not r.quick:
            support_option = graded_args[0]
            # The control: the uniform grid with the graded run's 4 dx support, so that grading and
            # support are not confounded (at 65^2 the uniform 4 dx run was the closer one).
            d = r.run(f"fig9_cavity_re{re}_uniform_n{n}_s4_rbf", ["cavity", "--re", re, "--n", n, "--method", method,
                                                                 support_option, "4", "--no-vtk"],
                      cost=35)
            if d is None:
                checks.append(Check("graded cavity", "rbf uniform 4 dx run", float("nan"), 0.0))
            else:
                runs["rbf uniform 4 dx"] = d
                dev["rbf uniform 4 dx"] = _deviation(d, "Ghia")
                checks.append(Check("graded cavity", f"Re {re} rbf uniform 4 dx max deviation from Ghia, n = {n}",
                                    dev["rbf uniform 4 dx"], None, "<=", "Ghia et al. (1982)"))
                checks.append(Check("graded cavity", f"Re {re} rbf uniform 4 dx max deviation from Erturk, n = {n}",
                                    _deviation(d, "Erturk"), None, "<=", "Erturk et al. (2005)"))
                if "rbf chebyshev" in dev:
                    checks.append(Check("graded cavity", f"Re {re} rbf graded minus uniform 4 dx deviation from Ghia",
                                        dev["rbf chebyshev"] - dev["rbf uniform 4 dx"], None, "<=", "Ghia et al. (1982)"))
        if f"{method} uniform" in dev and f"{method} chebyshev" in dev:
            # Figure 9's claim (the paper's RBF): graded nodes closer to Ghia than uniform ones with as
            # many. RBF-FD's difference is reported (its uniform run is already within 0.003 of Erturk);
            # at Re 100 on 33^2 (--quick) the wall layers are thick and grading is not expected to pay.
            bar = 0.0 if (method == "rbf" and not r.quick) else None
            checks.append(Check("graded cavity", f"Re {re} {method} graded minus uniform deviation from Ghia",
                                dev[f"{method} chebyshev"] - dev[f"{method} uniform"], bar, "<=", "Ghia et al. (1982)"))
            if method == "gsph-W3" and not r.quick:
                # GSPH's max deviation from Ghia is its v at the point where Ghia's own v is 0.02 off the
                # spectral results, the same for both grids: the claim is checked on u against Ghia and on
                # both components against Erturk.
                gu = _deviation_u(runs[f"{method} chebyshev"], "Ghia") - _deviation_u(runs[f"{method} uniform"], "Ghia")
                checks.append(Check("graded cavity", f"Re {re} {method} graded minus uniform max |u| deviation from Ghia",
                                    gu, 0.0, "<=", "Ghia et al. (1982)"))
                ge = _deviation(runs[f"{method} chebyshev"], "Erturk") - _deviation(runs[f"{method} uniform"], "Erturk")
                checks.append(Check("graded cavity", f"Re {re} {method} graded minus uniform deviation from Erturk",
                                    ge, 0.0, "<=", "Erturk et al. (2005)"))
    path = _centerline_figure(runs, figdir, "fig9_graded_cavity.png", f"Figure 9: graded cavity Re = {re}, {n}^2",
                              {"Ghia et al. 1982": reference(source)})
    fmt = ", ".join(f"{k} {v:.4f}" for k, v in dev.items())
    text = ("The paper's RBF on the eq-12 graded grid lands much closer to the published results than on uniform "
            f"nodes. Here Re {re} on {n}^2 nodes, max deviation from Ghia: {fmt}. At Re 1000 Ghia's v is itself up "
            "to 0.02 off the spectral results, so Erturk's deviation is listed too. The paper's MQ-RBF runs with a "
            "2 dx support on uniform nodes but needs 4 dx on the graded grid (2 dx diverges in the first step, 3 dx "
            "settles 0.17 from Ghia at 65^2); the check is the paper's comparison (graded 4 dx against uniform 2 dx), "
            "and the uniform run with the same 4 dx support is the control that separates grading from support. "
            "RBF-FD is our addition: its uniform run with the corners subtracted is already within 0.003 of Erturk "
            "at 129^2, the graded grid needs its wider 4 dx stencils (3 dx is unstable there), and for it grading "
            "does not pay at 129^2 (at 65^2 it did against Erturk: 0.0096 graded, 0.016 uniform). GSPH (W3, kappa 1.1) "
            "runs on the graded grid with its kernel stretched to each node's cell (--kernel-shape axes, the default): "
            "with the isotropic kernel, h from the longer side of the wall cells, its Laplacian has eigenvalues with "
            "positive real part there and the run diverges within a hundred steps; without the grad-h term it "
            "diverges too at kappa 1.1 but not at 1.05 (see the grad-h study). Its max deviation from Ghia is v at the point where Ghia's own v is "
            "off, the same on both grids, so its claim is checked on u against Ghia and against Erturk. The graded "
            "runs use one dt from the lid speed (--step-limit auto): the local step settled into an oscillation at "
            "the stability edge on the 33^2 graded grid.")
    if not r.quick and {"rbf chebyshev", "rbf uniform 4 dx"} <= runs.keys():
        eg, eu = _deviation(runs["rbf chebyshev"], "Erturk"), _deviation(runs["rbf uniform 4 dx"], "Erturk")
        text += (f" Against Erturk the MQ-RBF control (uniform, 4 dx) is {eu:.4f} off and the graded run {eg:.4f}: "
                 + ("the gain over the uniform 2 dx run is the support's, not the grading's." if eu < eg else
                    "grading adds to what the wider support gives."))
    return checks, [path], text


def natconv(r, figdir):
    """Table 1: natural convection beside de Vahl Davis and the paper's GSPH and RBF."""
    if r.quick:
        runs_spec = [("1e4", "33", "gsph"), ("1e4", "33", "rbf-fd")]
        bar = 0.02
    else:
        # GSPH-W4 and W5 at their 2D default kappa (1.08 and 0.9), reported.
        runs_spec = [("1e4", "65", "gsph"), ("1e5", "129", "gsph"), ("1e6", "129", "gsph"),
                     ("1e4", "65", "rbf-fd"), ("1e5", "65", "rbf-fd"), ("1e6", "65", "rbf-fd"),
                     ("1e5", "65", "gsph-W4"), ("1e5", "65", "gsph-W5")]
        bar = 0.01
    checks, rows = [], []
    for ra, n, method in runs_spec:
        method_args = ["--method", "gsph", "--kernel", method[5:]] if method.startswith("gsph-") else ["--method", method]
        d = r.run(f"table1_natconv_ra{ra}_{method}_n{n}", ["natconv", "--ra", ra, "--n", n] + method_args,
                  cost=int(n) ** 2 / 2000 * (3 if method == "rbf-fd" else 1) * (1 + math.log10(float(ra)) - 4))
        if d is None:
            checks.append(Check("natconv", f"Ra {ra} {method} run", float("nan"), 0.0))
            continue
        m = read_summary(d)["metrics"]
        dvd = [p for p in m["published"] if p["source"] == "devahldavis1983"][0]
        rows.append((f"{float(ra):g}", f"{method} {n}^2", m["u_max"], m["y_umax"], m["v_max"], m["x_vmax"], m["nu_avg_hot"]))
        # The 1 % bar asks for at least one method at every Ra: GSPH at the paper's 129^2.
        # RBF-FD runs on the cheaper 65^2 and is reported (Ra 1e5: -1.26 % there, -0.36 % at 129^2).
        method_bar = bar if (r.quick or method == "gsph") else None
        for q in ["u_max", "v_max"]:
            checks.append(Check("natconv", f"Ra {ra} {method} {n}^2 |{q} / dVD - 1|", abs(dvd[f"rel_dev_{q}"]),
                                method_bar, "<=", "de Vahl Davis (1983)"))
    paper = reference("paper_table1.csv")
    dvd_table = reference("devahldavis1983.csv")
    for i, ra in enumerate(paper["Ra"]):
        rows.append((f"{ra:g}", f"paper: {paper['source'][i]}", paper["u_max"][i], paper["y_umax"][i],
                     paper["v_max"][i], paper["x_vmax"][i], float("nan")))
    for i, ra in enumerate(dvd_table["Ra"]):
        if ra >= 1e4:
            rows.append((f"{ra:g}", "de Vahl Davis 1983", dvd_table["u_max"][i], dvd_table["y_umax"][i],
                         dvd_table["v_max"][i], dvd_table["x_vmax"][i], dvd_table["Nu_avg"][i]))
    rows.sort(key=lambda x: float(x[0]))
    lines = ["| Ra | source | u_max | y | v_max | x | Nu |", "|---|---|---|---|---|---|---|"]
    for row in rows:
        lines.append("| " + " | ".join([row[0], row[1]] + [("" if (isinstance(v, float) and math.isnan(v)) else f"{v:.4g}")
                                                             for v in row[2:]]) + " |")
    text = ("The paper's Table 1 puts its GSPH and RBF within a few percent of de Vahl Davis and Leal et al. "
            "Here Pr = 0.71 at steady state (Newton), u_max on x = 0.5 and v_max on y = 0.5 interpolated on the lines, "
            "Nu the mean on the hot wall. The 1 % bar is checked for GSPH (the issue asks it of at least one "
            "method at each Ra); RBF-FD runs on 65^2 and is reported, as are GSPH-W4 and W5 at Ra 1e5 on 65^2, each "
            "at its default kappa.\n\n" + "\n".join(lines))
    return checks, [], text


def burgers1d(r, figdir):
    """Figure 8: adaptive 1D Burgers solution and node positions against time."""
    d = r.run("fig8_burgers1d_adaptive", ["burgers1d-adaptive", "--no-vtk"])
    if d is None:
        return [Check("burgers1d", "run", float("nan"), 0.0)], [], ""
    m = read_summary(d)["metrics"]
    worst = max(e["relative"] for e in m["errors"])
    checks = [Check("burgers1d", "max error / max|u| over the output times (adaptive)", worst, 0.01, "<=",
                    "Hopf-Cole solution (SPEC 6.7)"),
              Check("burgers1d", "largest node count", m["max_nodes"], None)]
    # The node bar: at most a quarter of the nodes a uniform grid needs for the same error, i.e.
    # a uniform grid with four times the adaptive run's largest node count is still less accurate. The
    # paper's rule is reported; the scaled indicator (ours: |u_xx| (dx/dx0)^2 > 5) carries the bar.
    scaled = r.run("fig8_burgers1d_adaptive_scaled", ["burgers1d-adaptive", "--no-vtk", "--indicator",
                                                     "scaled-second-derivative", "--threshold", "5"])
    quarter = {}
    for name, run, bar in [("paper's rule", d, None), ("scaled indicator", scaled, 0.0)]:
        if run is None:
            checks.append(Check("burgers1d", f"{name} run", float("nan"), 0.0))
            continue
        rm = read_summary(run)["metrics"]
        rw = max(e["relative"] for e in rm["errors"])
        n4 = 4 * rm["max_nodes"] + 1  # odd, so that x = 0, where the shock sits, is a node (the better uniform grid)
        u = r.run(f"fig8_burgers1d_uniform_n{n4}", ["burgers1d-adaptive", "--no-vtk", "--uniform", "--n0", str(n4)])
        if u is None:
            checks.append(Check("burgers1d", f"uniform {n4} nodes run", float("nan"), 0.0))
            continue
        uw = max(e["relative"] for e in read_summary(u)["metrics"]["errors"])
        quarter[name] = (rw, rm["max_nodes"], uw, n4)
        if name == "scaled indicator":
            checks.append(Check("burgers1d", "scaled indicator: max error / max|u| (adaptive)", rw, 0.01, "<=",
                                "Hopf-Cole solution (SPEC 6.7)"))
        checks.append(Check("burgers1d", f"{name}: adaptive error minus uniform error with 4x the nodes ({n4})",
                            rw - uw, bar, "<=", "Hopf-Cole solution (SPEC 6.7)"))
    snaps = read_csv(os.path.join(d, "snapshots.csv"))
    nodes = read_csv(os.path.join(d, "nodes.csv"))
    fig, axes = plt.subplots(2, 1, figsize=(6, 7))
    axes[0].plot(nodes["x"], nodes["t"], "k.", ms=0.5)
    axes[0].set_ylabel("t")
    axes[0].set_title("Figure 8: node positions against time")
    for t in sorted(set(snaps["t"]))[1::2]:
        q = select(snaps, t=t)
        axes[1].plot(q["x"], q["u"], "o", ms=2, label=f"t = {t:.3f}")
        axes[1].plot(q["x"], q["u_exact"], "k-", lw=0.7)
    axes[1].set_xlabel("x")
    axes[1].set_ylabel("u (lines: Hopf-Cole)")
    axes[1].legend(fontsize=7)
    text = (f"The paper halves the spacing where u_xx > 20 and shows its RBF solution on the analytical one. Here "
            f"(RBF-FD, nu = 0.01/pi) the worst error is {100 * worst:.3f}% of max|u| with at most {m['max_nodes']} nodes.")
    for name, (rw, nodes, uw, n4) in quarter.items():
        text += (f" {name[0].upper() + name[1:]}: {100 * rw:.3f}% with at most {nodes} nodes; the uniform grid with "
                 f"{n4} nodes {100 * uw:.3f}%.")
    text += (" The paper's rule refines to the finest level wherever |u_xx| > 20, far out on the shock's flanks, so "
             "a uniform grid with four times its nodes is more accurate; the scaled indicator asks four times the "
             "curvature for each further halving and meets the issue's quarter bar.")
    return checks, [_save(fig, figdir, "fig8_burgers1d_adaptive.png")], text


def burgers2d(r, figdir):
    """The 2D adaptive front against a uniform lattice with four times the nodes."""
    if r.quick:
        base = ["burgers2d-adaptive", "--nu", "0.01", "--times", "0.25", "--no-vtk"]
        a = r.run("burgers2d_adaptive", base + ["--n0", "17"])
    else:
        # IMEX (diffusion implicit): faster than RK3 on the adaptive run (docs/imex.md).
        base = ["burgers2d-adaptive", "--no-vtk", "--scheme", "imex-ars343"]
        a = r.run("burgers2d_adaptive", base, cost=6)
    if a is None:
        return [Check("burgers2d", "run", float("nan"), 0.0)], [], ""
    ma = read_summary(a)["metrics"]
    n_uniform = math.ceil(math.sqrt(4 * ma["max_nodes"]))
    u = r.run("burgers2d_uniform", base + ["--uniform", "--n0", str(n_uniform)])
    checks = [Check("burgers2d", "adaptive largest node count", ma["max_nodes"], None)]
    if u is None:
        return checks + [Check("burgers2d", "uniform run", float("nan"), 0.0)], [], ""
    mu = read_summary(u)["metrics"]
    checks.append(Check("burgers2d", f"adaptive max error minus uniform {n_uniform}^2 max error",
                        ma["max_error"] - mu["max_error"], 0.0, "<=", "exact front"))
    text = (f"Adaptive front: {ma['max_nodes']} nodes at most, max error {ma['max_error']:.2e}; uniform "
            f"{n_uniform}^2 = {n_uniform ** 2} nodes: {mu['max_error']:.2e}." +
            ("" if r.quick else " Both step with IMEX (--scheme imex-ars343)."))
    # GSPH on the same front (within 3x RBF-FD's max error at the same node counts):
    # W3 with the gradient exact on cubics and the fourth-order Laplacian at symmetric stencils.
    gsph = ["--method", "gsph", "--kernel", "W3", "--gsph-order", "3", "--gsph-laplacian", "quartic"]
    g = r.run("burgers2d_adaptive_gsph_o3_quartic", base + (["--n0", "17"] if r.quick else []) + gsph, cost=3)
    if g is None:
        return checks + [Check("burgers2d", "gsph-W3 order 3 quartic run", float("nan"), 0.0)], [], text
    mg = read_summary(g)["metrics"]
    checks.append(Check("burgers2d", "gsph-W3 order 3 quartic: largest node count over RBF-FD's",
                        mg["max_nodes"] / ma["max_nodes"], None))
    checks.append(Check("burgers2d", "gsph-W3 order 3 quartic: max error over RBF-FD's", mg["max_error"] / ma["max_error"],
                        3.0, "<=", "exact front"))
    text += (f" GSPH-W3 (--gsph-order 3 --gsph-laplacian quartic): {mg['max_nodes']} nodes at most, max error "
             f"{mg['max_error']:.2e}, {mg['max_error'] / ma['max_error']:.2f}x RBF-FD's.")
    return checks, [], text


def burgers3d_adaptive(r, figdir):
    """The 3D adaptive front, RBF-FD and GSPH (W3, W4 and W5 at their 3D defaults), each
    against a uniform lattice with four times the RBF-FD run's largest node count."""
    if r.quick:
        base = ["burgers3d-adaptive", "--nu", "0.02", "--max-levels", "1", "--times", "0.1,0.2", "--no-vtk"]
        lattice = ["--n0", "9"]
    else:
        base, lattice = ["burgers3d-adaptive", "--no-vtk"], []
    checks, lines = [], []
    runs = {}
    for method in ("rbf-fd", "gsph-W3", "gsph-W4", "gsph-W5"):
        extra = ["--method", "rbf-fd"] if method == "rbf-fd" else ["--method", "gsph", "--kernel", method[-2:]]
        a = r.run(f"burgers3d_adaptive_{method}", base + lattice + extra, cost=4)
        if a is None:
            checks.append(Check("burgers3d-adaptive", f"{method} run", float("nan"), 0.0))
            continue
        runs[method] = (read_summary(a)["metrics"], extra)
    if "rbf-fd" not in runs:
        return checks, [], ""
    ma, extra = runs["rbf-fd"]
    n_uniform = math.ceil((4 * ma["max_nodes"]) ** (1.0 / 3.0))
    for method, (m, extra) in runs.items():
        u = r.run(f"burgers3d_uniform_{method}_n{n_uniform}", base + extra + ["--uniform", "--n0", str(n_uniform)], cost=4)
        checks.append(Check("burgers3d-adaptive", f"{method}: adaptive largest node count", m["max_nodes"], None))
        if u is None:
            checks.append(Check("burgers3d-adaptive", f"{method}: uniform run", float("nan"), 0.0))
            continue
        mu = read_summary(u)["metrics"]
        last_a, last_u = m["errors"][-1], mu["errors"][-1]
        # The quick setting has one level: its finest spacing is the uniform lattice's, so it can
        # only match it; the comparison is reported without a bar there.
        bar = None if r.quick else 0.0
        checks.append(Check("burgers3d-adaptive", f"{method}: adaptive max error minus uniform {n_uniform}^3 max error",
                            m["max_error"] - mu["max_error"], bar, "<=", "exact front"))
        # L1: the volume-weighted mean (the L1 norm over the cube); the node mean weights the
        # refined front by its node count.
        checks.append(Check("burgers3d-adaptive",
                            f"{method}: adaptive L1 minus uniform {n_uniform}^3 L1 at the last output",
                            last_a["l1_area_error"] - last_u["l1_area_error"], bar, "<=", "exact front"))
        lines.append(f"{method}: {m['max_nodes']} nodes at most, max error {m['max_error']:.2e}, L1 "
                     f"{last_a['l1_area_error']:.2e}; uniform {n_uniform}^3 = {n_uniform ** 3} nodes: "
                     f"{mu['max_error']:.2e}, L1 {last_u['l1_area_error']:.2e}.")
    # GSPH-W3 with the gradient exact on cubics and the fourth-order Laplacian, as on the 2D front
    # (measured 1.8x RBF-FD's max error at the default setting; the order-2 GSPH is at 12x).
    gsph = ["--method", "gsph", "--kernel", "W3", "--gsph-order", "3", "--gsph-laplacian", "quartic"]
    g = r.run("burgers3d_adaptive_gsph-W3_o3_quartic", base + lattice + gsph, cost=4)
    if g is None:
        checks.append(Check("burgers3d-adaptive", "gsph-W3 order 3 quartic run", float("nan"), 0.0))
    else:
        mg = read_summary(g)["metrics"]
        ratio = mg["max_error"] / ma["max_error"]
        checks.append(Check("burgers3d-adaptive", "gsph-W3 order 3 quartic: max error over RBF-FD's", ratio,
                            None if r.quick else 3.0, "<=", "exact front"))
        lines.append(f"gsph-W3 --gsph-order 3 --gsph-laplacian quartic: {mg['max_nodes']} nodes at most, max error "
                     f"{mg['max_error']:.2e} ({ratio:.2f}x RBF-FD's), L1 {mg['errors'][-1]['l1_area_error']:.2e}.")
    return checks, [], " ".join(lines)


CASES = [("Figure 1: derivative accuracy", derivative_study), ("Figure 2: heat conduction", heat),
         ("Figures 3-4: 3D Burgers", burgers3d), ("Figure 5: Poiseuille flow", poiseuille),
         ("Figures 6-7: lid-driven cavity", cavity), ("Table 1: natural convection", natconv),
         ("Figure 8: adaptive 1D Burgers", burgers1d), ("Figure 9: graded cavity", graded_cavity),
         ("Adaptive 2D Burgers front", burgers2d), ("Adaptive 3D Burgers front", burgers3d_adaptive),
         ("The grad-h study (paper eq 11)", grad_h_study), ("DFG benchmark 2D-1", dfg2d1),
         ("DFG benchmark 2D-2", dfg2d2)]
