#!/usr/bin/env bash
# Benchmark: `meshfree burgers3d --n 41 --nu 0.05` to t = 1.5 for GSPH (the
# baseline of this invocation) and MQ-RBF, split into operator build and time stepping, with
# node-steps per second and the wall-time ratio RBF / GSPH. Target: each run under 60 s.
# Usage: benchmarks/burgers3d.sh [build-dir] [n]
set -euo pipefail
build=${1:-build}
n=${2:-41}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for m in gsph rbf; do
  start=$(date +%s%N)
  "$build/meshfree" burgers3d --n "$n" --nu 0.05 --method "$m" --no-vtk --out "$out/$m" > "$out/$m.log"
  end=$(date +%s%N)
  echo "$m $(( (end - start) / 1000000 ))e-3" >> "$out/wall.txt"
done
/usr/bin/python3 - "$out" <<'PY'
import json, sys, os
out = sys.argv[1]
wall = dict(line.split() for line in open(os.path.join(out, "wall.txt")))
print(f"{'method':8} {'nodes':>7} {'wall s':>8} {'build s':>8} {'step s':>8} {'steps':>6} {'node-steps/s':>13} {'L1(t=1.5)':>10}")
for m in ("gsph", "rbf"):
    s = json.load(open(os.path.join(out, m, "summary.json")))
    t = s["timings"]
    l1 = s["metrics"]["l1_error"][-1]["l1_u"]
    print(f"{m:8} {s['parameters']['nodes']:7d} {float(wall[m]):8.2f} {t['operator_build']:8.2f} "
          f"{t['solve']:8.2f} {s['metrics']['steps']:6d} {s['metrics']['node_steps_per_second']:13.3e} {l1:10.3e}")
print(f"wall-time ratio rbf / gsph: {float(wall['rbf']) / float(wall['gsph']):.2f}")
PY
