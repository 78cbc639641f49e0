"""Reading the runs' outputs: meshfree CSV files (comment lines start with '#', then a header)
and summary.json, and the project's copy of the published reference tables."""
import csv
import json
import math
import os

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
REFERENCE = os.path.join(ROOT, "problems", "reference")


def read_csv(path):
    """Columns of a meshfree CSV as a dict of lists (numbers where they parse)."""
    with open(path) as f:
        rows = [line for line in f if not line.startswith("#") and line.strip()]
    reader = csv.reader(rows)
    header = next(reader)
    cols = {h: [] for h in header}
    for row in reader:
        for h, v in zip(header, row):
            try:
                cols[h].append(float(v))
            except ValueError:
                cols[h].append(v)
    return cols


def read_summary(run_dir):
    with open(os.path.join(run_dir, "summary.json")) as f:
        return json.load(f)


def reference(name):
    return read_csv(os.path.join(REFERENCE, name))


def select(cols, **where):
    """The rows of cols where every column equals the given value, as a new dict of lists."""
    keep = [i for i in range(len(next(iter(cols.values()))))
            if all(cols[k][i] == v for k, v in where.items())]
    return {k: [v[i] for i in keep] for k, v in cols.items()}


def finite(x):
    return isinstance(x, float) and math.isfinite(x)
