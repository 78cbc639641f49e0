"""The grad-h study (paper eq 11, SPEC 3): the effect of dropping the dW/dh grad h term of a variable
smoothing length, for GSPH and for standard SPH, on the graded cavity and the adaptive 1D Burgers
run, and GSPH on the 2D adaptive front's CGAL-adapted nodes, as a table. The paper says
it is "not in general known how much error is involved"; here each configuration runs with
--grad-h on and off and the table gives both results side by side (a run that diverges is listed
as such, with its step). Standard SPH provides no second derivatives d2u/dx2 for the 2D front's
refinement indicator, so it has no 2D row."""
import re as regex

from runner import Check
from tables import read_summary


def _diverged_step(r, label):
    m = regex.search(r"diverged at step (\d+)", r.failures.get(label, ""))
    return f"diverged (step {m.group(1)})" if m else "failed"


def _cavity_cell(d):
    dev = [x for x in read_summary(d)["metrics"]["deviation"] if x["source"].startswith("Ghia")][0]
    steady = read_summary(d)["metrics"]["steady"]
    return (max(dev["max_abs_u"], dev["max_abs_v"]), f"{dev['max_abs_u']:.4f} / {dev['max_abs_v']:.4f}"
            + ("" if steady else " (not steady)"))


def _burgers_cell(d):
    m = read_summary(d)["metrics"]
    worst = max(e["relative"] for e in m["errors"])
    return worst, f"{100 * worst:.3f} % with {m['max_nodes']} nodes"


def grad_h_study(r, figdir):
    """Table: graded cavity (Re 100 on 33^2, and in full mode 65^2 and Re 1000 on 65^2) and the
    adaptive 1D Burgers demo (SPEC 6.7 defaults; --quick: to t = 1/pi), GSPH-W3 / SPH-W3 in the cavity and
    GSPH-W4 / SPH-W4 (the kernel default) in the 1D run, each with the grad-h term on and off."""
    cavities = [("100", "33")] if r.quick else [("100", "33"), ("100", "65"), ("1000", "65")]
    rows, checks = [], []
    for re, n in cavities:
        # GSPH at its default kappa 1.1 and at 1.05, further inside its stable range (SPEC 5).
        for method, kappa in [("gsph", None), ("gsph", "1.05"), ("sph", None)]:
            cells = {}
            for g in ["on", "off"]:
                label = f"gradh_cavity_re{re}_n{n}_{method}_{g}" + (f"_k{kappa}" if kappa else "")
                d = r.run(label, ["cavity", "--re", re, "--n", n, "--grading", "chebyshev", "--method", method,
                                  "--kernel", "W3"] + (["--kappa", kappa] if kappa else []) +
                          ["--grad-h", g, "--no-vtk"], cost=0.5 if n == "33" else 2)
                cells[g] = _cavity_cell(d) if d is not None else (None, _diverged_step(r, label))
            rows.append((f"graded cavity Re {re}, {n}^2 (max dev. from Ghia u / v)",
                         f"{method}-W3" + (f" kappa {kappa}" if kappa else ""), cells))
    times = ["--times", "0.31831"] if r.quick else []
    for method in ["gsph", "sph"]:
        cells = {}
        for g in ["on", "off"]:
            label = f"gradh_burgers1d_{method}_{g}" + ("_t1" if r.quick else "")
            d = r.run(label, ["burgers1d-adaptive", "--method", method, "--grad-h", g, "--no-vtk"] + times,
                      cost=0.5 if method == "gsph" else 1.5)
            cells[g] = _burgers_cell(d) if d is not None else (None, _diverged_step(r, label))
        rows.append(("adaptive 1D Burgers (max error over max abs u)", f"{method}-W4", cells))
    # The 2D adaptive front with GSPH-W3 (its positive Laplacian on the adapted nodes).
    # With --gsph-order 3 the gradient is exact on cubics, and the front's error is no longer the
    # gradient's: the row shows what the grad-h term costs then.
    # With --gsph-laplacian quartic as well, the Laplacian is fourth order at the symmetric stencils.
    front = ["--nu", "0.01", "--n0", "17", "--times", "0.25"] if r.quick else []
    # (gradient order, run-label suffix, extra options, the row's method text)
    variants = [("2", "", [], ""), ("3", "_o3", [], ", --gsph-order 3"),
                ("3", "_o3q", ["--gsph-laplacian", "quartic"], ", --gsph-order 3 --gsph-laplacian quartic")]
    for order, suffix, extra, shown in variants:
        cells = {}
        for g in ["on", "off"]:
            label = f"gradh_burgers2d_gsph_{g}" + suffix + ("_quick" if r.quick else "")
            d = r.run(label, ["burgers2d-adaptive", "--method", "gsph", "--kernel", "W3", "--gsph-order", order,
                              "--grad-h", g, "--no-vtk"] + extra + front, cost=0.5 if r.quick else 3)
            if d is not None:
                m = read_summary(d)["metrics"]
                cells[g] = (m["max_error"], f"max error {m['max_error']:.3e} with {m['max_nodes']} nodes")
            else:
                cells[g] = (None, _diverged_step(r, label))
        rows.append(("adaptive 2D Burgers front (max error)", "gsph-W3" + shown, cells))
    lines = ["| case | method | grad-h on | grad-h off |", "|---|---|---|---|"]
    for case, method, cells in rows:
        lines.append(f"| {case} | {method} | {cells['on'][1]} | {cells['off'][1]} |")
        on, off = cells["on"][0], cells["off"][0]
        what = f"{case.split(' (')[0]} {method}"
        checks.append(Check("grad-h", f"{what}: grad-h off minus on", off - on if None not in (on, off)
                            else float("nan"), None, "<=", "paper eq 11"))
    # What the code's default (grad-h on where h varies) must deliver: the GSPH graded cavity runs
    # to a steady state and the 1D demo with GSPH stays within the 1 % bar.
    for case, method, cells in rows:
        if method.startswith("gsph") and "kappa" not in method and "2D" not in case:
            bar = 0.01 if "Burgers" in case else 0.05
            checks.append(Check("grad-h", f"{case.split(' (')[0]} {method} with grad-h on", cells["on"][0]
                                if cells["on"][0] is not None else float("nan"), bar, "<=",
                                "Hopf-Cole solution" if "Burgers" in case else "Ghia et al. (1982)"))
    text = ("Paper eq 11 adds dW/dh grad h to the kernel gradient when the smoothing length varies and says it "
            "is not known how much error dropping it involves. Each run below is made with the term (--grad-h on, "
            "the default where h varies) and without it. On the eq-12 graded grid h = kappa dx_i varies by sqrt(2); "
            "GSPH uses its axis-stretched kernel there. In the 1D run h follows the adapted spacing, which changes "
            "by factors of 2 between levels. GSPH's default kappa 1.1 is near the edge of its stable range on the graded "
            "grid (1.05-1.15 with the axis-stretched kernel, tests/core/operators/test_stability.cpp), so it is also run at 1.05. "
            "On the 2D adaptive front GSPH runs on the CGAL-adapted nodes with its positive Laplacian; "
            "standard SPH gives no d2u/dx2 for that refinement indicator, so it has no 2D row.\n\n"
            + "\n".join(lines))
    return checks, [], text
