#!/usr/bin/python3
"""Reruns every case of SPEC §6, checks each against its exact solution or published table,
prints a pass/fail table with the figures, draws the paper's figures beside the published data
and regenerates docs/results.md (docs/results-quick.md with --quick). Exits 1 if a check fails.

  /usr/bin/python3 validation/validate.py --quick        (reduced sizes, a few minutes)
  /usr/bin/python3 validation/validate.py                (the paper's sizes)
  /usr/bin/python3 validation/validate.py --jobs 2       (two runs at a time, one thread each)
  /usr/bin/python3 validation/validate.py --only cavity,natconv --build build

Needs Debian's python3 with matplotlib (scripts/install-deps.sh installs it)."""
import argparse
import contextlib
import io
import os
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from cases import CASES  # noqa: E402
from report import current_commit, write_report  # noqa: E402
from runner import Runner  # noqa: E402
from tables import ROOT  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="reduced sizes (minutes instead of the paper's sizes)")
    ap.add_argument("--build", default=os.path.join(ROOT, "build"), help="build directory holding meshfree")
    ap.add_argument("--out", default=None, help="run directory (default runs/validation[-quick])")
    ap.add_argument("--only", default="", help="comma-separated case functions, e.g. cavity,natconv")
    ap.add_argument("--jobs", type=int, default=1, help="runs at a time (each with cores/jobs OpenMP threads)")
    ap.add_argument("--reuse", action="store_true",
                    help="keep runs that finished earlier with the same command (their <out>/<run>.done record)")
    args = ap.parse_args()

    binary = os.path.join(args.build, "meshfree")
    if not os.access(binary, os.X_OK):
        sys.exit(f"validate: no meshfree executable at {binary} (--build names the build directory)")
    suffix = "-quick" if args.quick else ""
    out = args.out or os.path.join(ROOT, "runs", "validation" + suffix)
    only = {s for s in args.only.split(",") if s}
    # A subset (--only) reports into the run directory, so that docs/ always holds a whole run's report.
    docs = os.path.join(out, "report") if only else os.path.join(ROOT, "docs")
    figdir = os.path.join(docs, "figures" + suffix)
    os.makedirs(figdir, exist_ok=True)
    known = {fn.__name__ for _, fn in CASES}
    if only - known:
        sys.exit(f"validate: unknown case(s) {sorted(only - known)} for --only; valid: {sorted(known)}")

    if args.jobs < 1:
        sys.exit(f"validate: --jobs = {args.jobs}: must be at least 1")
    runner = Runner(binary, out, args.quick, args.jobs, args.reuse, current_commit())
    cases = [(title, fn) for title, fn in CASES if not only or fn.__name__ in only]
    start = time.monotonic()
    if args.jobs > 1:
        # Planning pass: the cases only name their runs (their figures go to a scratch folder).
        runner.planning = True
        with tempfile.TemporaryDirectory() as scratch:
            for _, fn in cases:
                with contextlib.redirect_stdout(io.StringIO()):
                    try:
                        fn(runner, scratch)
                    except Exception:  # noqa: BLE001 - a case without its data may fail to plot
                        pass
        runner.planning = False
        runner.run_planned()
    sections = []
    for title, fn in cases:
        print(f"[validate] == {title}", flush=True)
        checks, figures, text = fn(runner, figdir)
        sections.append((title, checks, figures, text))
    wall = time.monotonic() - start

    all_checks = [c for _, cs, _, _ in sections for c in cs]
    width = max(len(c.what) for c in all_checks) if all_checks else 10
    print(f"\n{'status':6}  {'check':{width}}  {'value':>11}  {'bar':>11}")
    for c in all_checks:
        bar = "" if c.limit is None else f"{c.relation} {c.limit:.3g}"
        value = "nan" if c.value is None else f"{c.value:.4g}"
        print(f"{c.status:6}  {c.what:{width}}  {value:>11}  {bar:>11}")
    failed = [c for c in all_checks if not c.passed]
    print(f"\n[validate] {len(all_checks) - len(failed)} of {len(all_checks)} checks passed, {len(failed)} failed; "
          f"wall time {wall:.0f} s")
    report = os.path.join(docs, f"results{suffix}.md")
    write_report(report, sections, runner, wall, args.quick)
    print(f"[validate] wrote {os.path.relpath(report, ROOT)} and {os.path.relpath(figdir, ROOT)}/")
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
