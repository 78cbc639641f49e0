#!/usr/bin/python3
"""Soak: the time-dependent cases run back to back, each interrupted at random moments by
SIGTERM or kill -9 and restarted from its checkpoint until it finishes; every finished run's CSV
tables must equal its uninterrupted twin's byte for byte (one thread; the twin runs with the same
--checkpoint-interval, since checkpoint times are stops of the time loop). A SIGTERM must end the
run within 5 s with exit 143; a run must never end with another code than 0, 143 or (kill -9)
-9; summary.json must end "ok" after the last restart. With --mpi 2 the distributed cases run
under mpirun on 2 processes (their twin too): mpirun answers SIGTERM with exit 1, and a restart
repartitions, so the tables must agree to 1e-10 (the suite's tolerance for process counts).
A kill -9 reaches the whole job (mpirun and its ranks, which live in process groups of their
own); no process of an attempt may outlive it by 5 s, and an attempt that does not end is a hang
(a failure, the job killed). A failed attempt's whole stderr is kept in the output folder.

Usage: validation/soak.py EXE [--minutes M] [--seed S] [--mpi P] [--out DIR]
Prints one line per finished run (case, interruptions, restarts, verdict) and a summary."""
import argparse
import atexit
import glob
import json
import os
import random
import shutil
import signal
import subprocess
import sys
import time

CASES = {  # name: (arguments, runs distributed)
    "heat": (["heat", "--n", "41", "--method", "rbf-fd", "--times", "0.01,0.02,0.03", "--checkpoint-interval", "0.004"], True),
    "burgers3d": (["burgers3d", "--n", "17", "--times", "0.1,0.2", "--checkpoint-interval", "0.03"], True),
    "poiseuille": (["poiseuille", "--n", "21", "--re", "100", "--checkpoint-interval", "0.5"], True),
    "cavity-march": (["cavity", "--n", "25", "--re", "100", "--solver", "march", "--max-time", "6",
                      "--checkpoint-interval", "1"], True),
    "natconv-march": (["natconv", "--n", "17", "--solver", "march", "--max-time", "0.3",
                       "--checkpoint-interval", "0.05"], True),
    "burgers1d-adaptive": (["burgers1d-adaptive", "--times", "0.2,0.4", "--checkpoint-interval", "0.05"], False),
    "burgers2d-adaptive": (["burgers2d-adaptive", "--times", "0.1,0.2", "--checkpoint-interval", "0.03"], False),
    "burgers3d-adaptive": (["burgers3d-adaptive", "--n0", "9", "--times", "0.05,0.1", "--checkpoint-interval", "0.02"], False),
}


def launcher(mpi):
    if mpi <= 1:
        return []
    return ["mpirun", "--oversubscribe", "-np", str(mpi)]


def env():
    e = dict(os.environ, OMP_NUM_THREADS="1", OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    return e


def tables(d):
    return {os.path.basename(f): open(f, "rb").read() for f in sorted(glob.glob(os.path.join(d, "*.csv")))}


def same_numbers(a, b, tol=1e-10, floor=1e-4):
    """Two CSV texts with the same cells, numbers within tol of max(|x|, |y|, floor): a restart
    on several processes repartitions, so its sums run in another order (the suite's tolerance)."""
    ra = [r for r in a.decode().splitlines() if r and not r.startswith("#")]
    rb = [r for r in b.decode().splitlines() if r and not r.startswith("#")]
    if len(ra) != len(rb):
        return False
    for x, y in zip(ra, rb):
        for p, q in zip(x.split(","), y.split(",")):
            if p == q:
                continue
            try:
                if abs(float(p) - float(q)) > tol * max(abs(float(p)), abs(float(q)), floor):
                    return False
            except ValueError:
                return False
    return True


# The runs under way (each a session of its own): killed when the soak ends in any way but
# kill -9, so that no run outlives it and loads the machine.
RUNNING = set()


def descendants(pid):
    """pid's children, grandchildren, ...: mpirun puts each rank in a process group of its own,
    so a signal to mpirun's group does not reach them."""
    children = {}
    for d in os.listdir("/proc"):
        if d.isdigit():
            try:
                ppid = int(open(f"/proc/{d}/stat").read().rsplit(")", 1)[1].split()[1])
            except (OSError, IndexError, ValueError):
                continue
            children.setdefault(ppid, []).append(int(d))
    out, todo = [], [pid]
    while todo:
        for c in children.get(todo.pop(), []):
            out.append(c)
            todo.append(c)
    return out


def kill_job(pid, sig):
    """sig to the run's process group and to every process below it (mpirun's ranks)."""
    for target in [pid] + descendants(pid):
        try:
            if target == pid:
                os.killpg(pid, sig)
            else:
                os.kill(target, sig)
        except ProcessLookupError:
            pass


def alive(pid):
    try:
        return open(f"/proc/{pid}/stat").read().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


def stop_runs():
    for pid in list(RUNNING):
        kill_job(pid, signal.SIGKILL)


atexit.register(stop_runs)
for _sig in (signal.SIGTERM, signal.SIGHUP):
    signal.signal(_sig, lambda s, _f: sys.exit(128 + s))


def twin(exe, name, args, mpi, out):
    d = os.path.join(out, f"twin-{name}-{mpi}")
    if not os.path.exists(os.path.join(d, "summary.json")):
        start = time.time()
        subprocess.run(launcher(mpi) + [exe] + args + ["--threads", "1", "--no-vtk", "--out", d],
                       env=env(), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True, timeout=1800)
        with open(d + ".seconds", "w") as f:
            f.write(str(time.time() - start))
    return d, float(open(d + ".seconds").read())


def keep_stderr(out, name, k, attempt, text):
    """A failed attempt's whole stderr, kept beside the runs for the report; returns its path."""
    path = os.path.join(out, f"stderr-{name}-{k}-{attempt}.txt")
    with open(path, "wb") as f:
        f.write(text)
    return path


def interrupted_run(exe, name, args, mpi, out, k, rng, wall):
    d = os.path.join(out, f"run-{name}-{mpi}-{k}")
    shutil.rmtree(d, ignore_errors=True)
    cmd = launcher(mpi) + [exe] + args + ["--threads", "1", "--no-vtk", "--out", d]
    cuts, problems = [], []
    for attempt in range(12):  # each attempt starts from the last checkpoint, if any
        restart = ["--restart", d] if os.path.exists(os.path.join(d, "checkpoint.cbor")) else []
        launched = time.time()
        p = subprocess.Popen(cmd + restart, env=env(), stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                             start_new_session=True)
        RUNNING.add(p.pid)
        cut = attempt < 4 and rng.random() < 0.8
        if cut:
            try:
                p.wait(timeout=rng.uniform(0.2, 1.2) * wall)
            except subprocess.TimeoutExpired:
                how = rng.choice(["TERM", "KILL"])
                ranks = descendants(p.pid)
                start = time.time()
                # SIGTERM as a user sends it (to mpirun, which passes it on); kill -9 to the
                # whole job, ranks included, as a machine's failure would end it.
                if how == "TERM":
                    os.killpg(p.pid, signal.SIGTERM)
                else:
                    kill_job(p.pid, signal.SIGKILL)
                try:
                    p.wait(timeout=5)
                except subprocess.TimeoutExpired:
                    kill_job(p.pid, signal.SIGKILL)
                    p.wait()
                    problems.append(f"SIGTERM not honoured within 5 s (attempt {attempt})")
                # No process of this attempt may outlive it into the next one's folder.
                for _ in range(100):
                    if not any(alive(r) for r in ranks):
                        break
                    time.sleep(0.05)
                else:
                    problems.append(f"a process outlived its mpirun by 5 s after {how} (attempt {attempt})")
                    for r in ranks:
                        try:
                            os.kill(r, signal.SIGKILL)
                        except ProcessLookupError:
                            pass
                took = time.time() - start
                cuts.append(f"{how}@{took:.1f}s")
                # mpirun answers a SIGTERM with its own exit code (1), having stopped the ranks
                expected = ({143} if mpi <= 1 else {143, 1}) if how == "TERM" else {-9, 137}
                # This attempt began if it wrote summary.json (a restart's folder holds the last one's).
                summary = os.path.join(d, "summary.json")
                began = os.path.exists(summary) and os.path.getmtime(summary) >= launched - 0.01
                if how == "TERM" and p.returncode not in expected and p.returncode != 0 and not (
                        p.returncode == -15 and not began):  # before main: the default action
                    kept = keep_stderr(out, name, k, attempt, p.stderr.read())
                    problems.append(f"SIGTERM ended with exit {p.returncode} (stderr: {kept})")
                RUNNING.discard(p.pid)
                continue
        else:
            try:
                p.wait(timeout=max(600.0, 20 * wall))
            except subprocess.TimeoutExpired:  # a hang: recorded, and the job ended
                kill_job(p.pid, signal.SIGKILL)
                p.wait()
                RUNNING.discard(p.pid)
                problems.append(f"attempt {attempt} did not end within {max(600.0, 20 * wall):.0f} s "
                                f"(stderr: {keep_stderr(out, name, k, attempt, p.stderr.read())})")
                break
        RUNNING.discard(p.pid)
        rc = p.returncode
        err = p.stderr.read().decode("utf-8", "replace")
        if rc == 0:
            break
        if rc not in (143, -9, 137) and not (mpi > 1 and rc == 1 and cuts):
            kept = keep_stderr(out, name, k, attempt, err.encode())
            problems.append(f"exit {rc}: {err.strip()[-200:]} (stderr: {kept})")
            break
    status = json.load(open(os.path.join(d, "summary.json"))).get("status") if os.path.exists(os.path.join(d, "summary.json")) else None
    if status != "ok":
        problems.append(f"summary.json status {status}")
    return d, cuts, problems


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("exe")
    ap.add_argument("--minutes", type=float, default=60.0)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--mpi", type=int, default=1)
    ap.add_argument("--out", default="/tmp/meshfree-soak")
    a = ap.parse_args()
    exe = os.path.abspath(a.exe)
    os.makedirs(a.out, exist_ok=True)
    rng = random.Random(a.seed)
    names = [n for n, (_, dist) in CASES.items() if a.mpi <= 1 or dist]
    end = time.time() + 60.0 * a.minutes
    runs = failures = cuts_total = 0
    k = 0
    while time.time() < end:
        name = names[k % len(names)]
        args = CASES[name][0]
        ref, wall = twin(exe, name, args, a.mpi, a.out)
        d, cuts, problems = interrupted_run(exe, name, args, a.mpi, a.out, k, rng, wall)
        if not problems:
            got, want = tables(d), tables(ref)
            if not want:
                problems.append("the twin wrote no CSV table")
            for f in sorted(set(got) | set(want)):
                equal = got.get(f) == want.get(f) or (
                    a.mpi > 1 and f in got and f in want and same_numbers(got[f], want[f]))
                if not equal:
                    problems.append(f"{f} differs from the uninterrupted run's")
        runs += 1
        cuts_total += len(cuts)
        failures += bool(problems)
        print(f"soak: {name:20s} np {a.mpi}  cuts {' '.join(cuts) or '-':32s} "
              f"{'ok: tables equal the twin' if not problems else 'FAIL: ' + '; '.join(problems)}", flush=True)
        if not problems:
            shutil.rmtree(d, ignore_errors=True)
        k += 1
    print(f"soak: {runs} runs, {cuts_total} interruptions, {failures} failures, {a.minutes:g} minutes, np {a.mpi}")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
