#!/usr/bin/env bash
# Benchmark of issue 4: `meshfree cavity --re 1000 --n 129` to steady state with the direct
# pressure solve, for the given methods (default: GSPH-W3, the cavity's default, then RBF-FD),
# with operator build / stepping split, steps, and the deviation from Erturk et al.
# Usage: benchmarks/cavity.sh [build-dir] [method ...]
set -euo pipefail
build=${1:-build}
shift || true
methods=("${@:-gsph rbf-fd}")
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for m in ${methods[@]}; do
  start=$(date +%s%N)
  "$build/meshfree" cavity --re 1000 --n 129 --method "$m" --kernel W3 --no-vtk --out "$out/$m" > "$out/$m.log"
  end=$(date +%s%N)
  echo "$m $(( (end - start) / 1000000 ))e-3" >> "$out/wall.txt"
done
/usr/bin/python3 - "$out" <<'PY'
import json, os, sys
out = sys.argv[1]
wall = dict(line.split() for line in open(os.path.join(out, "wall.txt")))
print(f"{'method':8} {'wall s':>8} {'build s':>8} {'step s':>8} {'steps':>7} {'t_steady':>9} {'dev u':>7} {'dev v':>7}")
for m, w in wall.items():
    s = json.load(open(os.path.join(out, m, "summary.json")))
    t, k = s["timings"], s["metrics"]
    erturk = [d for d in k["deviation"] if d["source"].startswith("Erturk")][0]
    print(f"{m:8} {float(w):8.1f} {t['operator_build']:8.2f} {t['solve']:8.1f} {k['steps']:7d} "
          f"{k['time']:9.1f} {erturk['max_abs_u']:7.4f} {erturk['max_abs_v']:7.4f}")
PY
