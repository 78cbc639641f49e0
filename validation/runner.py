"""Runs meshfree subcommands for the validation cases and records what each one checks.

A Check compares one measured figure with a tolerance taken from the exact solution, a
published table or the issue's acceptance bar; informational figures (no bar) are Checks with
limit None and never fail."""
import dataclasses
import os
import subprocess
import sys
import time


@dataclasses.dataclass
class Check:
    case: str
    what: str
    value: float
    limit: float | None
    relation: str = "<="  # value relation limit passes
    against: str = ""     # the exact solution or table compared with

    @property
    def passed(self):
        if self.limit is None:
            return True
        if self.value is None or self.value != self.value:
            return False
        return self.value <= self.limit if self.relation == "<=" else self.value >= self.limit

    @property
    def status(self):
        return "info" if self.limit is None else ("pass" if self.passed else "FAIL")


class Runner:
    """Runs `meshfree <args> --out <out>/<label>`; shows which case runs, and its wall time."""

    def __init__(self, binary, out, quick):
        self.binary, self.out, self.quick = binary, out, quick
        self.wall = {}
        self.failures = {}
        self.tty = sys.stdout.isatty()

    def run(self, label, args):
        run_dir = os.path.join(self.out, label)
        cmd = [self.binary] + args + ["--out", run_dir]
        shown = " ".join(["meshfree"] + args)
        print(f"[validate] running {label}: {shown}", flush=True)
        start = time.monotonic()
        log_path = run_dir + ".log"
        os.makedirs(self.out, exist_ok=True)
        with open(log_path, "w") as log:
            proc = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT)
            while proc.poll() is None:
                time.sleep(0.5)
                if self.tty:
                    print(f"\r[validate]   {label}: {time.monotonic() - start:7.1f} s", end="", flush=True)
        elapsed = time.monotonic() - start
        if self.tty:
            print("\r", end="")
        self.wall[label] = (shown, elapsed)
        if proc.returncode != 0:
            with open(log_path) as f:
                tail = f.read().strip().splitlines()[-1:] or [""]
            self.failures[label] = f"exit {proc.returncode}: {tail[0]}"
            print(f"[validate]   {label} FAILED after {elapsed:.1f} s ({self.failures[label]})", flush=True)
            return None
        print(f"[validate]   {label} done in {elapsed:.1f} s", flush=True)
        return run_dir
