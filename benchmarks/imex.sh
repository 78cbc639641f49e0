#!/usr/bin/env bash
# Benchmark: IMEX time stepping (--scheme imex-ars343 and imex-ars443,
# diffusion implicit) against the explicit SSP-RK3 baseline, run in the same invocation, for
#   burgers3d --n N --nu 0.25 --method rbf-fd        (to t = 1.5; N = 41 by default; the explicit
#                                                     run alone takes about 13 minutes at 41)
#   burgers2d-adaptive --method rbf-fd               (node set changed about 150 times)
#   heat --n 81 --method rbf-fd (IMEX at 20x the explicit step, which heat needs given)
# Each row: wall seconds, peak memory, steps, the error against the exact solution, and the
# wall-time ratio IMEX / explicit.
# Usage: benchmarks/imex.sh [build-dir] [N]
set -euo pipefail
build=${1:-build}
n=${2:-41}
exe=$(cd "$build" && pwd)/meshfree
[ -x "$exe" ] || { echo "imex.sh: no $exe (build first)" >&2; exit 2; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
# shellcheck source=benchmarks/timed_run.sh
source "$(dirname "$0")/timed_run.sh"

run() {  # run NAME ARGS... -> "wall peak_MB steps error dt"
  local name=$1
  timed_run imex.sh "$@"
  /usr/bin/python3 - "$out/$name" "$out/$name.time" <<'P'
import json, sys
s = json.load(open(sys.argv[1] + "/summary.json"))
wall, kb = open(sys.argv[2]).read().split()[-2:]
m = s["metrics"]
if s["case"] == "burgers3d":
    err = max(e["l1_u"] for e in m["l1_error"])            # worst L1 over the output times
elif s["case"] == "heat":
    err = m["errors"][-1]["max_all"]                       # max error at the last output
else:
    err = m["errors"][-1]["max_error"]                     # burgers2d-adaptive, last output
dt = s["parameters"]["time"]["dt"]
print(f"{float(wall):.1f} {int(kb) / 1024:.0f} {m['steps']} {err:.3e} {dt if dt else '-'}")
P
}

row() { printf "| %-44s | %7s | %6s | %7s | %9s | %5s |\n" "$@"; }
ratio() { /usr/bin/python3 -c "print(f'{$1 / $2:.2f}')"; }
row "run" "wall s" "peak MB" "steps" "error" "ratio"
row "---" "---" "---" "---" "---" "---"
b3="burgers3d --n $n --nu 0.25 --method rbf-fd"
read w1 m1 s1 e1 d1 < <(run b3_rk3 $b3)
read w2 m2 s2 e2 d2 < <(run b3_imex $b3 --scheme imex-ars343)
read w3 m3 s3 e3 d3 < <(run b3_imex443 $b3 --scheme imex-ars443)
row "$b3 (worst L1), rk3" "$w1" "$m1" "$s1" "$e1" "1.00"
row "... --scheme imex-ars343" "$w2" "$m2" "$s2" "$e2" "$(ratio "$w2" "$w1")"
row "... --scheme imex-ars443" "$w3" "$m3" "$s3" "$e3" "$(ratio "$w3" "$w1")"
b2="burgers2d-adaptive --method rbf-fd"
read w1 m1 s1 e1 d1 < <(run b2_rk3 $b2)
read w2 m2 s2 e2 d2 < <(run b2_imex $b2 --scheme imex-ars343)
row "$b2 (max error, t = 1.5), rk3" "$w1" "$m1" "$s1" "$e1" "1.00"
row "... --scheme imex-ars343" "$w2" "$m2" "$s2" "$e2" "$(ratio "$w2" "$w1")"
h="heat --n 81 --method rbf-fd"
read w1 m1 s1 e1 d1 < <(run heat_rk3 $h)
dt=$(/usr/bin/python3 -c "print(20 * $d1)")
read w2 m2 s2 e2 d2 < <(run heat_imex $h --scheme imex-ars343 --dt "$dt")
row "$h (max error, t = 0.08), rk3" "$w1" "$m1" "$s1" "$e1" "1.00"
row "... --scheme imex-ars343 --dt 20x" "$w2" "$m2" "$s2" "$e2" "$(ratio "$w2" "$w1")"
