#!/usr/bin/python3
"""Fuzzes the readers that take files from users: the TOML options file (--config), the
reference CSV tables (--reference-dir) and the geometry files (meshfree nodes --geometry, from
examples/geometry, the STL surface beside them). Each input is a valid file with random mutations (bytes
flipped, inserted or deleted, lines duplicated, dropped, swapped or truncated, keys, values and
numbers replaced by hostile ones); every run must exit 0 or 2 within the timeout (3 only for a
run that starts and then fails with a stated reason, which a mutated value can cause: a larger
dt that diverges). A crash (a signal, an uncaught exception's abort), an exit 3 with a C++
library exception's message (basic_string::substr, stoll: a reader's own bug), or a hang fails. Deterministic for a seed.

Usage: validation/fuzz_inputs.py EXE [--count N] [--seed S] [--jobs J] [--out DIR]
Prints a table of outcomes per reader and the failing inputs (kept in DIR/failures)."""
import argparse
import concurrent.futures
import os
import random
import shutil
import subprocess
import sys
import tempfile

HOSTILE_VALUES = ["", "nan", "inf", "-inf", "1e309", "-1e309", "0", "-0", "1e-320", "99999999999999999999",
                  "0x10", "1_000", '"', '""', "'", "[", "]", "{}", "[1,2]", "true", "\x00", "é", "🙂" * 3,
                  "1" * 500, "-", "+", ".", "e5", "1e", "--n", "= 3", "\\", "\\u0000"]
SAFE_RUN = {  # a short run of each case whose options file is fuzzed
    "heat": ["heat", "--n", "11", "--times", "0.001,0.002", "--no-vtk"],
    "burgers1d-adaptive": ["burgers1d-adaptive", "--n0", "17", "--max-levels", "2", "--times", "0.01", "--no-vtk"],
}


def mutate_text(text, rng):
    lines = text.split("\n")
    for _ in range(rng.randint(1, 4)):
        op = rng.randrange(9)
        if not lines:
            lines = [""]
        i = rng.randrange(len(lines))
        if op == 0 and "=" in lines[i]:  # a hostile value
            lines[i] = lines[i].split("=", 1)[0] + "=" + rng.choice(HOSTILE_VALUES)
        elif op == 1 and "=" in lines[i]:  # a hostile key
            lines[i] = rng.choice(HOSTILE_VALUES + ["n", "[heat]", "restart", "out"]) + "=" + lines[i].split("=", 1)[1]
        elif op == 2:
            lines.insert(i, lines[i])  # a duplicated line
        elif op == 3:
            del lines[i]
        elif op == 4:
            j = rng.randrange(len(lines))
            lines[i], lines[j] = lines[j], lines[i]
        elif op == 5:
            lines[i] = lines[i][: rng.randrange(len(lines[i]) + 1)]  # truncated
        elif op == 6:
            lines.insert(i, rng.choice(["[heat]", "[cavity]", "[", "#", "x", "a=b=c", "[[heat]]", "n=1\rn=2"]))
        elif op == 7 and "," in lines[i]:  # a CSV field replaced
            f = lines[i].split(",")
            f[rng.randrange(len(f))] = rng.choice(HOSTILE_VALUES + ["1e3", "-5", "0.5"])
            lines[i] = ",".join(f)
        else:
            lines[i] = lines[i] + "," * rng.randint(0, 2)
    data = bytearray("\n".join(lines).encode("utf-8", "surrogateescape"))
    for _ in range(rng.choice([0, 0, 1, 3])):  # raw byte damage
        if data:
            data[rng.randrange(len(data))] = rng.randrange(256)
    if rng.random() < 0.05:
        data = data[: rng.randrange(len(data) + 1)]
    return bytes(data)


def run_one(exe, args, timeout):
    try:
        p = subprocess.run([exe] + args, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, timeout=timeout)
        return p.returncode, p.stderr.decode("utf-8", "replace")[-400:]
    except subprocess.TimeoutExpired:
        return "hang", ""


# What a C++ library's own exception says (an uncaught logic error, not a stated failure).
LIBRARY_ERRORS = ["std::", "terminate", "basic_string", "stoll", "stoi", "stod", "stol", "vector::",
                  "map::at", "bad_alloc", "out_of_range", "invalid_argument", "bad_function_call"]


def verdict(rc, err):
    if rc in (0, 2):
        return "ok"
    if rc == 3 and "run failed" in err and not any(m in err for m in LIBRARY_ERRORS):
        return "ok"
    return "FAIL"


def config_case(exe, base_dir, k, rng):
    name = rng.choice(sorted(SAFE_RUN))
    seed_run = os.path.join(base_dir, "seed-" + name)
    text = open(os.path.join(seed_run, "run.toml"), encoding="utf-8").read()
    d = os.path.join(base_dir, f"c{k}")
    os.makedirs(d)
    path = os.path.join(d, "run.toml")
    open(path, "wb").write(mutate_text(text, rng))
    rc, err = run_one(exe, [name, "--config", path, "--out", os.path.join(d, "run")], 60)
    return "config", path, rc, err, d


def table_case(exe, base_dir, k, rng, reference):
    d = os.path.join(base_dir, f"t{k}")
    shutil.copytree(reference, d)
    table, case = rng.choice([("ghia1982_re100.csv", ["cavity", "--re", "100", "--n", "13"]),
                              ("devahldavis1983.csv", ["natconv", "--n", "13", "--newton-coarsest", "0"]),
                              ("paper_table1.csv", ["natconv", "--n", "13", "--newton-coarsest", "0"])])
    path = os.path.join(d, table)
    open(path, "wb").write(mutate_text(open(path, encoding="utf-8").read(), rng))
    rc, err = run_one(exe, case + ["--reference-dir", d, "--no-vtk", "--out", os.path.join(d, "run")], 60)
    return "table", path, rc, err, d


GEOMETRIES = ["dfg2d.toml", "keyhole.toml", "sphere_in_box.toml", "dfg2d_re20.toml", "wedge_in_box.toml"]


def geometry_case(exe, base_dir, k, rng, examples):
    d = os.path.join(base_dir, f"g{k}")
    os.makedirs(d)
    name = rng.choice(GEOMETRIES)
    shutil.copy(os.path.join(examples, "wedge.stl"), d)
    path = os.path.join(d, name)
    open(path, "wb").write(mutate_text(open(os.path.join(examples, name), encoding="utf-8").read(), rng))
    rc, err = run_one(exe, ["nodes", "--geometry", path, "--no-vtk", "--no-stencils", "--max-nodes", "300000",
                            "--out", os.path.join(d, "run")], 120)
    return "geometry", path, rc, err, d


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("exe")
    ap.add_argument("--count", type=int, default=3000)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--out", default=None)
    a = ap.parse_args()
    exe = os.path.abspath(a.exe)
    here = os.path.dirname(os.path.abspath(__file__))
    reference = os.path.join(here, "..", "problems", "reference")
    examples = os.path.join(here, "..", "examples", "geometry")
    base = a.out or tempfile.mkdtemp(prefix="meshfree-fuzz-")
    shutil.rmtree(base, ignore_errors=True)
    os.makedirs(os.path.join(base, "failures"))
    for name, args in SAFE_RUN.items():  # the valid files the mutations start from
        rc, err = run_one(exe, args + ["--out", os.path.join(base, "seed-" + name)], 120)
        if rc != 0:
            sys.exit(f"fuzz_inputs: the seed run of {name} failed: {err}")
    rng = random.Random(a.seed)
    jobs = []
    with concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
        for k in range(a.count):
            r = random.Random(rng.random())
            if k % 3 == 0:
                jobs.append(pool.submit(config_case, exe, base, k, r))
            elif k % 3 == 1:
                jobs.append(pool.submit(table_case, exe, base, k, r, reference))
            else:
                jobs.append(pool.submit(geometry_case, exe, base, k, r, examples))
        tally, failures, stated = {}, [], {}
        for j in jobs:
            reader, path, rc, err, d = j.result()
            key = (reader, str(rc))
            tally[key] = tally.get(key, 0) + 1
            if verdict(rc, err) == "FAIL":
                keep = os.path.join(base, "failures", os.path.basename(d) + "-" + os.path.basename(path))
                shutil.copy(path, keep)
                failures.append((reader, keep, rc, err.strip().splitlines()[-1:] if err else ""))
            else:
                if rc == 3:
                    last = err.strip().splitlines()[-1] if err.strip() else ""
                    stated[last[:110]] = stated.get(last[:110], 0) + 1
                shutil.rmtree(d, ignore_errors=True)
    print(f"fuzz_inputs: {a.count} mutated inputs, seed {a.seed}")
    for (reader, rc), n in sorted(tally.items()):
        print(f"  {reader:8s} exit {rc:>4s}: {n}")
    for msg, n in sorted(stated.items(), key=lambda x: -x[1])[:8]:
        print(f"  exit 3 ({n}x): {msg}")
    for f in failures:
        print("FAIL", *f)
    print(f"fuzz_inputs: {len(failures)} failures (inputs kept in {base}/failures)")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
