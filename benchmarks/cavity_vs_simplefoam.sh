#!/usr/bin/env bash
# Benchmark: the steady Re 1000 cavity by Newton (`meshfree cavity --re 1000 --n 129`,
# GSPH-W3 and RBF-FD) beside OpenFOAM's simpleFoam on 128^2 cells (../shared/anchors, what a user
# would run instead), in one invocation: simpleFoam runs before and after ours and each of our
# runs is reported as a ratio to the mean of the two. Then the issue's other targets: natconv
# Ra 1e6 on 129^2 and the graded 129^2 cavities (GSPH-W3, the paper's MQ-RBF with a 4 dx support,
# RBF-FD). BENCH_LARGE=1 adds the 257^2 RBF-FD cavity beside simpleFoam 256^2, with peak memory.
# Every run prints wall seconds, peak resident memory and the deviation from Erturk et al. (2005).
# Usage: benchmarks/cavity_vs_simplefoam.sh [build-dir]
# Needs openfoam and openfoam-examples (installed here through apt-get when missing, as root).
set -euo pipefail
build=${1:-build}
exe=$(cd "$build" && pwd)/meshfree
here=$(cd "$(dirname "$0")" && pwd)
anchor=$here/../../shared/anchors/simplefoam_cavity.sh
[ -x "$exe" ] || { echo "cavity_vs_simplefoam.sh: no $exe (build first)" >&2; exit 2; }
[ -f "$anchor" ] || { echo "cavity_vs_simplefoam.sh: no anchor script $anchor" >&2; exit 2; }
if ! dpkg-query -W -f='${Status}' openfoam-examples 2>/dev/null | grep -q "install ok installed"; then
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends openfoam openfoam-examples >/dev/null
fi
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
# shellcheck source=benchmarks/timed_run.sh
source "$(dirname "$0")/timed_run.sh"

foam() {  # foam N -> "wall erturk_u erturk_v"
  local log=$out/foam_$1.log
  bash "$anchor" "$1" "$out/foam_case_$1" >"$log" 2>&1
  local wall=$(sed -n 's/.*wall \([0-9.]*\) s.*/\1/p' "$log")
  local dev=$(sed -n 's/^erturk2005_re1000: max|u - u_ref| = \([0-9.]*\), max|v - v_ref| = \([0-9.]*\).*/\1 \2/p' "$log")
  echo "$wall $dev"
}

ours() {  # ours NAME ARGS... -> "wall peak_MB dev_u dev_v newton_steps factorisations"
  local name=$1
  timed_run cavity_vs_simplefoam.sh "$@"
  /usr/bin/python3 - "$out/$name" "$out/$name.time" <<'P'
import json, sys
s = json.load(open(sys.argv[1] + "/summary.json"))
wall, kb = open(sys.argv[2]).read().split()[-2:]
m = s["metrics"]
dev = [d for d in m.get("deviation", []) if d["source"].startswith("Erturk")]
du, dv = (dev[0]["max_abs_u"], dev[0]["max_abs_v"]) if dev else (float("nan"), float("nan"))
nw = m.get("newton", {})
print(f"{float(wall):.2f} {int(kb) / 1024:.0f} {du:.4f} {dv:.4f} {nw.get('newton_iterations', '-')} {nw.get('factorizations', '-')}")
P
}

row() { printf "| %-34s | %8s | %6s | %7s | %-15s | %6s | %5s |\n" "$@"; }
echo "Re 1000 lid-driven cavity, steady state; ratio = wall / simpleFoam 128^2's (mean of the runs before and after)"
read f1 fu fv < <(foam 128)
read g_wall g_mem g_u g_v g_n g_f < <(ours gsph-W3 cavity --re 1000 --n 129 --method gsph --kernel W3)
read r_wall r_mem r_u r_v r_n r_f < <(ours rbf-fd cavity --re 1000 --n 129 --method rbf-fd)
read f2 fu2 fv2 < <(foam 128)
fmean=$(/usr/bin/python3 -c "print(round(($f1 + $f2) / 2, 2))")
ratio() { /usr/bin/python3 -c "print(f'{$1 / $2:.2f}')"; }
row "run" "wall s" "ratio" "peak MB" "Erturk max u/v" "Newton" "LUs"
row "---" "---" "---" "---" "---" "---" "---"
row "simpleFoam 128^2 (before, after)" "$f1, $f2" "1.00" "-" "$fu / $fv" "-" "-"
row "meshfree GSPH-W3 129^2, Newton" "$g_wall" "$(ratio "$g_wall" "$fmean")" "$g_mem" "$g_u / $g_v" "$g_n" "$g_f"
row "meshfree RBF-FD 129^2, Newton" "$r_wall" "$(ratio "$r_wall" "$fmean")" "$r_mem" "$r_u / $r_v" "$r_n" "$r_f"

echo
echo "Other targets (wall s, peak MB, Erturk max u/v or de Vahl Davis deviation, Newton steps, LU factorisations)"
row "run" "wall s" "" "peak MB" "deviation" "Newton" "LUs"
row "---" "---" "---" "---" "---" "---" "---"
read w m u v n f < <(ours natconv-1e6 natconv --ra 1e6 --n 129)
dvd=$(/usr/bin/python3 -c "
import json; s = json.load(open('$out/natconv-1e6/summary.json'))
p = [r for r in s['metrics']['published'] if r['source'] == 'devahldavis1983'][0]
print(f\"u {100 * p['rel_dev_u_max']:+.2f}% v {100 * p['rel_dev_v_max']:+.2f}%\")")
row "natconv Ra 1e6 129^2 GSPH-W3" "$w" "" "$m" "$dvd" "$n" "$f"
for spec in "gsph-W3:--method gsph --kernel W3" "rbf-4dx:--method rbf --rbf-support 4" "rbf-fd-4dx:--method rbf-fd --rbf-fd-support 4"; do
  name=${spec%%:*}
  read w m u v n f < <(ours "graded-$name" cavity --re 1000 --n 129 --grading chebyshev ${spec#*:})
  row "graded cavity 129^2 $name" "$w" "" "$m" "$u / $v" "$n" "$f"
done
if [ "${BENCH_LARGE:-0}" = 1 ]; then
  echo
  echo "257^2 RBF-FD beside simpleFoam 256^2"
  read f3 fu3 fv3 < <(foam 256)
  read w m u v n f < <(ours rbf-fd-257 cavity --re 1000 --n 257 --method rbf-fd)
  row "simpleFoam 256^2" "$f3" "1.00" "-" "$fu3 / $fv3" "-" "-"
  row "meshfree RBF-FD 257^2, Newton" "$w" "$(ratio "$w" "$f3")" "$m" "$u / $v" "$n" "$f"
fi
