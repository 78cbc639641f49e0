#!/usr/bin/env bash
# meshfree flow --t-end (the projection march with a pressure outflow and hyperviscosity): plane
# Poiseuille flow stays exact at every step, with SSP-RK3 and with IMEX ARS(3,4,3) (the floor's drag 1.2 and lift -2.4, the probes'
# pressure difference 1.2, each to 1e-8, in every row of forces.csv); the DFG channel at Re 100
# (2D-2) on its coarse nodes marches 0.3 s without diverging, its drag near the benchmark's; SIGTERM
# stops the march within seconds (exit 143, summary "interrupted", the steps so far in
# forces.csv); options of the march without --t-end, a refused scheme and adaptation refused
# with exit 2.
# Usage: expect_flow_unsteady.sh EXE OUT
set -u
exe=$1 out=$2
examples=$(dirname "$0")/../../examples/geometry
rm -rf "$out"
mkdir -p "$out"
fail() { echo "expect_flow_unsteady: $*"; exit 1; }

for scheme in rk3 imex-ars343; do
  "$exe" flow --geometry "$examples/channel_flow.toml" --nu 0.1 --force-part floor \
    --probes 0.5,0.5,1.5,0.5 --t-end 0.2 --frames 2 --scheme $scheme --out "$out/channel_$scheme" \
    >"$out/channel.log" 2>&1 || fail "the channel ($scheme) failed: $(tail -3 "$out/channel.log")"
  /usr/bin/python3 - "$out/channel_$scheme" <<'PYEOF' || fail "the channel's march ($scheme) is off"
import csv, json, sys
run = sys.argv[1]
s = json.load(open(run + "/summary.json"))
m = s["metrics"]
assert s["status"] == "ok", s["status"]
assert m["lift_periods"] == 0 and m["st"] is None, (m["lift_periods"], m["st"])
rows = list(csv.DictReader(l for l in open(run + "/forces.csv") if not l.startswith("#")))
assert len(rows) == m["steps"] >= 5, (len(rows), m["steps"])  # IMEX: 8 steps (nu L implicit), rk3: 52
assert abs(float(rows[-1]["t"]) - 0.2) < 1e-12, rows[-1]["t"]
worst = max(max(abs(float(r["drag"]) - 1.2), abs(float(r["lift"]) + 2.4),
                abs(float(r["delta_p"]) - 1.2)) for r in rows)
assert worst < 1e-8, worst
print("expect_flow_unsteady: channel", run.split("_")[-1], len(rows), "steps, worst force/dp error", worst)
PYEOF
done
[ -s "$out/channel_rk3/flow.pvd" ] || fail "no flow.pvd"

# DFG 2D-2 on 2,640 nodes: 0.3 s from the disturbed steady state, before the shedding (measured:
# c_D mean 2.964 over t >= 0.15 with imex-ars343 and with rk3, the steady Newton state's 3.015 on
# these nodes; the benchmark's shedding c_D swings between 3.16 and 3.23): within 10 % of the
# benchmark's mean 3.2.
"$exe" flow --geometry "$examples/dfg2d_re100.toml" --force-part cylinder --reference-speed 1 \
  --reference-length 0.1 --probes 0.15,0.2,0.25,0.2 --t-end 0.3 --no-vtk --threads 2 \
  --out "$out/dfg" >"$out/dfg.log" 2>&1 || fail "DFG 2D-2 failed: $(tail -3 "$out/dfg.log")"
/usr/bin/python3 - "$out/dfg/summary.json" <<'PYEOF' || fail "DFG 2D-2's drag is beyond its bound"
import json, sys
m = json.load(open(sys.argv[1]))["metrics"]
print(f"expect_flow_unsteady: DFG 2D-2 {m['nodes']} nodes, {m['steps']} steps of {m['dt']:.3g}: "
      f"c_D mean {m['c_d_mean']:.4f} max {m['c_d_max']:.4f}, max div {m['max_divergence']:.2g}")
assert m["dt"] <= m["explicit_limit"], (m["dt"], m["explicit_limit"])
assert m["max_divergence"] < 1e-8, m["max_divergence"]  # the projection's, off the outflow
assert 2.88 < m["c_d_mean"] < 3.52 and m["c_d_max"] < 3.7, (m["c_d_mean"], m["c_d_max"])
PYEOF

# SIGTERM during the march.
"$exe" flow --geometry "$examples/dfg2d_re100.toml" --force-part cylinder --t-end 100 --no-vtk \
  --out "$out/term" >"$out/term.log" 2>&1 &
pid=$!
for _ in $(seq 1 200); do  # until the march has begun (at most 20 s)
  grep -q "steps of dt" "$out/term.log" 2>/dev/null && break
  sleep 0.1
done
sleep 1
kill -TERM "$pid"
start=$(date +%s)
wait "$pid"
rc=$?
[ "$rc" -eq 143 ] || fail "SIGTERM: exit $rc, not 143: $(tail -3 "$out/term.log")"
[ $(($(date +%s) - start)) -le 5 ] || fail "SIGTERM took more than 5 s"
grep -q '"status": "interrupted"' "$out/term/summary.json" || fail "summary.json not interrupted"
[ "$(grep -vc '^#' "$out/term/forces.csv")" -gt 2 ] || fail "no steps in forces.csv"

subcommand=flow
. "$(dirname "$0")/refusal_helpers.sh"
g="$examples/dfg2d_re100.toml"
expect_refusal "--dt = 0.001: applies only with --t-end > 0" --geometry "$g" --dt 0.001 --out "$out/r1"
expect_refusal "--hyperviscosity = 0.1: applies only with --t-end > 0" --geometry "$g" \
  --hyperviscosity 0.1 --out "$out/r2"
expect_refusal "--scheme = euler: the flow marches with rk3, rk4, imex-ars232" --geometry "$g" \
  --t-end 1 --scheme euler --out "$out/r3"
expect_refusal "--adapt-cycles = 2: the unsteady run (--t-end > 0) does not refine yet" \
  --geometry "$g" --t-end 1 --adapt-cycles 2 --out "$out/r4"
expect_refusal "--measure-from" --geometry "$g" --t-end 1 --measure-from 2 --out "$out/r5"
expect_refusal "--scheme" --geometry "$g" --t-end 1 --scheme bdf7 --out "$out/r6"
for r in r1 r2 r3 r4 r5 r6; do [ ! -e "$out/$r" ] || fail "a refused run left output in $r"; done
echo "expect_flow_unsteady: ok"
