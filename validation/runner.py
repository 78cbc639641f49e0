"""Runs meshfree subcommands for the validation cases and records what each one checks.

A Check compares one measured figure with a tolerance taken from the exact solution, a
published table or the issue's acceptance bar; informational figures (no bar) are Checks with
limit None and never fail."""
import concurrent.futures
import dataclasses
import json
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
    """Runs `meshfree <args> --out <out>/<label>`; shows which case runs, and its wall time.

    With jobs > 1 the cases are first walked in a planning pass (run() only records the
    command), the distinct commands then run `jobs` at a time, costliest first, each with
    OMP_NUM_THREADS = cores / jobs, and a second pass of the cases reads their outputs."""

    def __init__(self, binary, out, quick, jobs=1, reuse=False, commit="unknown"):
        self.binary, self.out, self.quick, self.jobs, self.reuse = binary, out, quick, jobs, reuse
        self.commit = commit  # of the working tree the runs are made from, recorded with each run
        self.wall = {}
        self.failures = {}
        self.tty = sys.stdout.isatty()
        self.planning = False
        self.planned = {}  # label -> (args, cost)
        self.done = set()
        self.kept = set()  # runs taken over from an earlier invocation (--reuse)
        self.commits = {}  # label -> commit of the code a run was made with (from its .done record)

    def run(self, label, args, cost=0.1):
        """cost: a rough relative wall time, used to start the longest runs first."""
        if self.planning:
            if label in self.planned and self.planned[label][0] != args:
                raise ValueError(f"validate: run label {label} used for two different commands")
            self.planned[label] = (args, cost)
            return None
        run_dir = os.path.join(self.out, label)
        if label in self.done:
            return None if label in self.failures else run_dir
        self._execute(label, args)
        return None if label in self.failures else run_dir

    def run_planned(self):
        """Runs every planned command, `jobs` at a time (costliest first)."""
        order = sorted(self.planned.items(), key=lambda kv: -kv[1][1])
        threads = max(1, (os.cpu_count() or 1) // self.jobs)
        env = dict(os.environ, OMP_NUM_THREADS=str(threads))
        print(f"[validate] {len(order)} runs, {self.jobs} at a time, {threads} thread(s) each", flush=True)
        with concurrent.futures.ThreadPoolExecutor(max_workers=self.jobs) as pool:
            list(pool.map(lambda kv: self._execute(kv[0], kv[1][0], env, quiet=True), order))

    def _reused(self, label, shown):
        """With --reuse: a finished run of the same command (its <label>.done record) is kept."""
        done = os.path.join(self.out, label + ".done")
        if not self.reuse or not os.path.exists(done):
            return False
        with open(done) as f:
            record = json.load(f)
        summary = os.path.join(self.out, label, "summary.json")
        if record.get("command") != shown or not os.path.exists(summary):
            return False
        # The record must belong to the run now in the folder: a later run of the same command
        # that failed leaves its own, newer summary (status "failed"), never a record. (The
        # derivative study's summary has no status.)
        with open(summary) as f:
            status = json.load(f).get("status", "ok")
        if status != "ok" or os.path.getmtime(summary) > os.path.getmtime(done):
            return False
        self.wall[label] = (shown, record["wall"])
        self.commits[label] = record.get("commit", "unrecorded")
        self.done.add(label)
        self.kept.add(label)
        print(f"[validate]   {label}: kept from an earlier run ({record['wall']:.1f} s)", flush=True)
        return True

    def _execute(self, label, args, env=None, quiet=False):
        run_dir = os.path.join(self.out, label)
        cmd = [self.binary] + args + ["--out", run_dir]
        shown = " ".join(["meshfree"] + args)
        if self._reused(label, shown):
            return
        print(f"[validate] running {label}: {shown}", flush=True)
        done_record = os.path.join(self.out, label + ".done")
        if os.path.exists(done_record):
            os.remove(done_record)  # an earlier run's record; this run writes its own if it succeeds
        start = time.monotonic()
        log_path = run_dir + ".log"
        os.makedirs(self.out, exist_ok=True)
        with open(log_path, "w") as log:
            proc = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, env=env)
            while proc.poll() is None:
                time.sleep(0.5)
                if self.tty and not quiet:
                    print(f"\r[validate]   {label}: {time.monotonic() - start:7.1f} s", end="", flush=True)
        elapsed = time.monotonic() - start
        if self.tty and not quiet:
            print("\r", end="")
        self.wall[label] = (shown, elapsed)
        self.done.add(label)
        if proc.returncode != 0:
            with open(log_path) as f:
                tail = f.read().strip().splitlines()[-1:] or [""]
            self.failures[label] = f"exit {proc.returncode}: {tail[0]}"
            print(f"[validate]   {label} FAILED after {elapsed:.1f} s ({self.failures[label]})", flush=True)
            return
        self.commits[label] = self.commit
        with open(os.path.join(self.out, label + ".done"), "w") as f:
            json.dump({"command": shown, "wall": elapsed, "commit": self.commit}, f)
        print(f"[validate]   {label} done in {elapsed:.1f} s", flush=True)
