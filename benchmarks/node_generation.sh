#!/usr/bin/env bash
# Benchmark: the speed of `meshfree nodes` (the advancing-front Poisson-disk fill with its
# boundary) on the unit cube at about 1e4, 1e5 and 1e6 nodes, with the fill's seconds per node
# and the growth exponent between sizes (N log N would show as slightly above 1), and the
# quality at each size (the largest sizes without the stencil measure). Target: 1e6 nodes in
# 3D in at most 30 s on 2 cores.
# Usage: benchmarks/node_generation.sh [build-dir]
set -euo pipefail
build=${1:-build}
exe=$build/meshfree
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for h in 0.04 0.02 0.0093; do
  cat >"$out/cube$h.toml" <<TOML
dimension = 3
[spacing]
h = $h
[[shape]]
type = "box"
lo = [0.0, 0.0, 0.0]
hi = [1.0, 1.0, 1.0]
name = "wall"
TOML
  extra=()
  [ "$h" = 0.0093 ] && extra=(--no-stencils)
  /usr/bin/time -f "%e %M" -o "$out/$h.time" "$exe" nodes --geometry "$out/cube$h.toml" --no-vtk \
    "${extra[@]}" --out "$out/run$h" >"$out/$h.log" 2>&1 ||
    { echo "node_generation: h = $h failed:" >&2; tail -5 "$out/$h.log" >&2; exit 3; }
done
/usr/bin/python3 - "$out" <<'PY'
import json, math, sys
out = sys.argv[1]
print(f"{'h':>7} {'nodes':>9} {'fill s':>8} {'us/node':>8} {'exponent':>8} {'wall s':>7} {'peak MB':>8} "
      f"{'min sep/h':>9} {'empty ball/h':>12}")
prev = None
for h in ("0.04", "0.02", "0.0093"):
    s = json.load(open(f"{out}/run{h}/summary.json"))
    wall, peak = open(f"{out}/{h}.time").read().split()
    n, fill = s["metrics"]["nodes"], s["timings"]["fill"]
    exponent = f"{math.log(fill / prev[1]) / math.log(n / prev[0]):8.3f}" if prev else f"{'':8}"
    prev = (n, fill)
    m = s["metrics"]
    print(f"{h:>7} {n:9d} {fill:8.2f} {1e6 * fill / n:8.2f} {exponent} {float(wall):7.1f} {int(peak) / 1024:8.0f} "
          f"{m['min_interior_separation_over_h']:9.4f} {m['largest_empty_ball_over_h']:12.4f}")
PY
