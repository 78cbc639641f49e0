#!/usr/bin/env bash
# The steady flow on a geometry solved by Newton on 2 and 3 processes (one distributed system:
# the outflow's do-nothing rows and the pressure smoothing's D.(G p) split over them, MUMPS on
# the MPIAIJ Jacobian). Plane Poiseuille flow on 2 processes: drag, lift and the probes' Δp
# exact to 1e-8, as on one. The DFG 2D-1 channel's coarse nodes (RBF-FD degree 3, the smoothing's
# defaults): c_D, c_L, Δp and L_a, and the velocity, p and the vorticity at every node, equal the 1-process run's to 1e-10
# (relative) on 2 and 3 processes; so do two refinement cycles on 2 processes (every process
# refines the gathered state alike); summary.json records the processes, the progress is printed
# once, and the unsteady run on 2 processes is refused with exit 2.
# Usage: expect_distributed_flow.sh EXE OUT
set -u
exe=$1 out=$2
fail() { echo "expect_distributed_flow: $*"; exit 1; }
. "$(dirname "$0")/distributed_helpers.sh"
examples=$(dirname "$0")/../../examples/geometry

mpi 2 "$exe" flow --geometry "$examples/channel_flow.toml" --nu 0.1 --force-part floor \
  --probes 0.5,0.5,1.5,0.5 --out "$out/channel.2" >"$out/log" 2>&1 ||
  fail "the channel on 2 processes: $(cat "$out/log")"
/usr/bin/python3 - "$out/channel.2/summary.json" <<'P' || fail "the channel's figures on 2 processes are off"
import json, sys
s = json.load(open(sys.argv[1]))
m = s["metrics"]
assert s["status"] == "ok" and s["processes"]["count"] == 2, (s["status"], s["processes"])
for key, exact in (("drag", 1.2), ("lift", -2.4), ("delta_p", 1.2)):
    assert abs(m[key] - exact) < 1e-8, (key, m[key], exact)
print("channel on 2 processes: drag", m["drag"], "lift", m["lift"], "dp", m["delta_p"])
P

dfg=(flow --geometry "$examples/dfg2d_re20.toml" --force-part cylinder --reference-speed 0.2
  --reference-length 0.1 --probes 0.15,0.2,0.25,0.2 --wake-axis 0.25,0.2,2.2,0.2)
same_flow() {  # same_flow A B: the coefficients (of every cycle, if several) and the last fields agree
  [ "$(wc -l <"$1/cycles.csv")" -gt 3 ] && compare "$1" "$2" cycles.csv 1e-10
  local last
  last=$(ls "$1"/flow_*.vtu | tail -1)
  for f in velocity p vorticity; do fields "$last" "$2/$(basename "$last")" "$f"; done
  /usr/bin/python3 - "$1/summary.json" "$2/summary.json" <<'P' || fail "the summaries of $1 and $2 disagree"
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:])
p = b["processes"]
assert a["status"] == b["status"] == "ok", (a["status"], b["status"])
assert len(p["owned_nodes"]) == p["count"] > 1 and sum(p["owned_nodes"]) == b["metrics"]["nodes"], p
assert all(h > 0 for h in p["halo_nodes"]), p
for k in ("c_d", "c_l", "delta_p", "l_a"):
    assert abs(a["metrics"][k] - b["metrics"][k]) <= 1e-10 * abs(a["metrics"][k]), (k, a["metrics"][k], b["metrics"][k])
print("c_D", b["metrics"]["c_d"], "c_L", b["metrics"]["c_l"], "dp", b["metrics"]["delta_p"],
      "on", p["owned_nodes"], "halos", p["halo_nodes"])
P
}
"$exe" "${dfg[@]}" --out "$out/dfg.1" >/dev/null 2>"$out/err" || fail "DFG on 1 process: $(cat "$out/err")"
for np in 2 3; do
  mpi $np "$exe" "${dfg[@]}" --out "$out/dfg.$np" >"$out/log" 2>"$out/err" ||
    fail "DFG on $np processes: $(cat "$out/err")"
  same_flow "$out/dfg.1" "$out/dfg.$np"
done
[ "$(grep -c '^force on cylinder' "$out/log")" -eq 1 ] || fail "the progress is not printed once: $(cat "$out/log")"

"$exe" "${dfg[@]}" --adapt-cycles 2 --out "$out/adapt.1" >/dev/null 2>"$out/err" ||
  fail "the refinement cycles on 1 process: $(cat "$out/err")"
mpi 2 "$exe" "${dfg[@]}" --adapt-cycles 2 --out "$out/adapt.2" >/dev/null 2>"$out/err" ||
  fail "the refinement cycles on 2 processes: $(cat "$out/err")"
same_flow "$out/adapt.1" "$out/adapt.2"

mpi 2 "$exe" "${dfg[@]}" --t-end 0.1 --out "$out/unsteady" >"$out/log" 2>&1
code=$?
[ $code -eq 2 ] || fail "the unsteady run on 2 processes: exit $code, not 2: $(tail -3 "$out/log")"
grep -q -- "--t-end = 0.1: the unsteady flow marches on one process" "$out/log" ||
  fail "the unsteady run's refusal does not say why: $(tail -3 "$out/log")"
echo "expect_distributed_flow: ok"
