#!/usr/bin/env bash
# Benchmark: `meshfree cavity --re 1000 --n 129 --solver march` to steady state with the direct
# pressure solve, for the given runs (default: GSPH-W4 and RBF-FD, the issue's pair), with the
# wall time of each command, its split (operator build / Runge-Kutta predictor / pressure
# projection), steps, and the deviation from Erturk et al. The ratio column is each run's wall
# time over the first run's, measured in the same invocation.
# Usage: benchmarks/cavity.sh [build-dir] [run ...]   runs: gsph-W3 | gsph-W4 | gsph-W5 | rbf | rbf-fd,
# each optionally with the suffix -iterate for the paper's pressure iteration instead of the direct solve
# and/or -lid for one dt from the lid speed (--step-limit lid) instead of the default local step limit
# (e.g. rbf-fd-lid, rbf-fd-iterate-lid).
# CAVITY_N=33 (and CAVITY_RE=100) select another size for a quick check of the script (the iteration
# needs millions of sweeps at 129^2: compare it on e.g. CAVITY_N=17 CAVITY_RE=100 ... rbf-fd rbf-fd-iterate);
# CAVITY_OUT=dir keeps the runs' outputs there (default: a temporary directory, removed).
set -euo pipefail
build=${1:-build}
shift || true
runs=("${@:-gsph-W4 rbf-fd}")
if [ -n "${CAVITY_OUT:-}" ]; then
  out=$CAVITY_OUT
  rm -f "$out/wall.txt"
  mkdir -p "$out"
else
  out=$(mktemp -d)
  trap 'rm -rf "$out"' EXIT
fi
for r in ${runs[@]}; do
  m=${r%-lid}
  limit=auto
  [ "$m" != "$r" ] && limit=lid
  base_run=$m
  m=${m%-iterate}
  pressure=direct
  [ "$m" != "$base_run" ] && pressure=iterate
  case "$m" in
    gsph-W3|gsph-W4|gsph-W5) args=(--method gsph --kernel "${m#gsph-}") ;;
    rbf|rbf-fd) args=(--method "$m") ;;
    *) echo "cavity.sh: unknown run $r (gsph-W3 | gsph-W4 | gsph-W5 | rbf | rbf-fd, optionally -iterate, -lid)" >&2; exit 2 ;;
  esac
  args+=(--solver march --pressure "$pressure" --step-limit "$limit")
  start=$(date +%s%N)
  "$build/meshfree" cavity --re "${CAVITY_RE:-1000}" --n "${CAVITY_N:-129}" "${args[@]}" --no-vtk --out "$out/$r" > "$out/$r.log"
  end=$(date +%s%N)
  echo "$r $(( (end - start) / 1000000 ))e-3" >> "$out/wall.txt"
done
/usr/bin/python3 - "$out" <<'PY'
import json, os, sys
out = sys.argv[1]
wall = [line.split() for line in open(os.path.join(out, "wall.txt"))]
base = float(wall[0][1])
print(f"{'run':15} {'wall s':>8} {'ratio':>6} {'build s':>8} {'RK s':>8} {'proj s':>8} {'steps':>7} {'dt max':>8} {'t_steady':>9} "
      f"{'jumps':>5} {'Erturk u':>8} {'Erturk v':>8}")
for r, w in wall:
    s = json.load(open(os.path.join(out, r, "summary.json")))
    t, k = s["timings"], s["metrics"]
    erturk = ([d for d in k["deviation"] if d["source"].startswith("Erturk")] or
              [{"max_abs_u": float("nan"), "max_abs_v": float("nan")}])[0]
    print(f"{r:15} {float(w):8.1f} {float(w) / base:6.2f} {t['operator_build']:8.2f} {k['predictor_seconds']:8.1f} "
          f"{k['projection_seconds']:8.1f} {k['steps']:7d} {s['parameters'].get('dt_max', s['parameters']['dt']):8.5f} {k['time']:9.1f} {k.get('extrapolations', 0):5d} {erturk['max_abs_u']:8.4f} "
          f"{erturk['max_abs_v']:8.4f}")
PY
