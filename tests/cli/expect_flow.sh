#!/usr/bin/env bash
# meshfree flow on plane Poiseuille flow (examples/geometry/channel_flow.toml), which RBF-FD
# reproduces exactly on any nodes (the pressure smoothing vanishes on its linear pressure): the
# floor's drag 1.2 and lift -2.4 from the traction, the probes' pressure difference 1.2, each to
# 1e-8, no recirculation; the DFG benchmark 2D-1 on coarse nodes within stated bounds; bad input (no [boundary], a scalar's condition,
# an unknown force part, a reference speed without a length) refused with exit 2.
# Usage: expect_flow.sh EXE OUT
set -u
exe=$1 out=$2
examples=$(dirname "$0")/../../examples/geometry
rm -rf "$out"
mkdir -p "$out"
fail() { echo "expect_flow: $*"; exit 1; }

"$exe" flow --geometry "$examples/channel_flow.toml" --nu 0.1 --force-part floor \
  --probes 0.5,0.5,1.5,0.5 --wake-axis 0.1,0.5,1.9,0.5 --out "$out/channel" >"$out/channel.log" 2>&1 ||
  fail "the channel failed: $(cat "$out/channel.log")"
/usr/bin/python3 - "$out/channel/summary.json" <<'P' || fail "the channel's figures are off"
import json, sys
s = json.load(open(sys.argv[1]))
m = s["metrics"]
assert s["status"] == "ok", s["status"]
assert m["newton"]["converged"], m["newton"]
assert m["l_a"] == 0.0, m["l_a"]  # no backward flow
for key, exact in (("drag", 1.2), ("lift", -2.4), ("delta_p", 1.2)):
    assert abs(m[key] - exact) < 1e-8, (key, m[key], exact)
print("expect_flow: channel drag", m["drag"], "lift", m["lift"], "dp", m["delta_p"])
P
[ -s "$out/channel/flow_0000.vtu" ] || fail "no flow_0000.vtu"

# The DFG benchmark 2D-1 on its coarse nodes (2640, h = 0.02, 0.003 on the cylinder) against the
# reference values (c_D 5.57953523384, c_L 0.010618937712, dp 0.11752016697): measured c_D 1.9 %
# high, dp 1.0 % high, c_L 0.015 (seeds 2, 3: c_L 0.063, 0.023), the recirculation length 0.0829
# (2 % short of the benchmark's 0.0842-0.0852). Without the pressure smoothing c_L was -0.186
# and dp 3.6 % high.
"$exe" flow --geometry "$examples/dfg2d_re20.toml" --force-part cylinder --reference-speed 0.2 \
  --reference-length 0.1 --probes 0.15,0.2,0.25,0.2 --wake-axis 0.25,0.2,2.2,0.2 \
  --rbf-fd-degree 2 --no-vtk \
  --out "$out/dfg" >"$out/dfg.log" 2>&1 || fail "DFG 2D-1 failed: $(tail -3 "$out/dfg.log")"
/usr/bin/python3 - "$out/dfg/summary.json" <<'P' || fail "DFG 2D-1's coefficients are beyond their bounds"
import json, sys
m = json.load(open(sys.argv[1]))["metrics"]
cd, cl, dp = m["c_d"], m["c_l"], m["delta_p"]
la = m["l_a"]
print(f"expect_flow: DFG 2D-1 on {m['nodes']} nodes: c_D {cd:.4f} c_L {cl:.4f} dp {dp:.5f} L_a {la:.5f}")
assert 0.080 < la < 0.088, la
assert abs(cd / 5.57953523384 - 1) < 0.025, cd
assert abs(dp / 0.11752016697 - 1) < 0.025, dp
assert abs(cl) < 0.08, cl
P

# GSPH (order 2) on the same nodes: W3 and W5 (measured c_D +0.41 % and +0.45 %, dp +1.2 % and
# +1.4 %; W4, the default kernel, stops at Newton's first solve on these nodes, docs/geometry.md).
for kernel in W3 W5; do
  "$exe" flow --geometry "$examples/dfg2d_re20.toml" --force-part cylinder --reference-speed 0.2 \
    --reference-length 0.1 --probes 0.15,0.2,0.25,0.2 --method gsph --kernel $kernel --no-vtk \
    --out "$out/gsph_$kernel" >"$out/gsph.log" 2>&1 || fail "DFG 2D-1 with GSPH $kernel failed: $(tail -3 "$out/gsph.log")"
  /usr/bin/python3 - "$out/gsph_$kernel/summary.json" $kernel <<'P' || fail "DFG 2D-1 with GSPH $kernel is beyond its bounds"
import json, sys
m = json.load(open(sys.argv[1]))["metrics"]
print(f"expect_flow: DFG 2D-1 with GSPH {sys.argv[2]}: c_D {m['c_d']:.4f} c_L {m['c_l']:.4f} dp {m['delta_p']:.5f}")
assert abs(m["c_d"] / 5.57953523384 - 1) < 0.01, m["c_d"]
assert abs(m["delta_p"] / 0.11752016697 - 1) < 0.025, m["delta_p"]
assert abs(m["c_l"]) < 0.05, m["c_l"]
P
done

subcommand=flow
. "$(dirname "$0")/refusal_helpers.sh"
expect_refusal "the flow needs a \[boundary\] table" --geometry "$examples/dfg2d.toml" --out "$out/r1"
sed 's/floor = { type = "wall" }/floor = { type = "dirichlet" }/' "$examples/channel_flow.toml" >"$out/scalar.toml"
expect_refusal "floor: type = dirichlet: the flow takes wall, inflow or outflow" \
  --geometry "$out/scalar.toml" --out "$out/r2"
expect_refusal "--force-part = roof: no part of the domain has that name" \
  --geometry "$examples/channel_flow.toml" --force-part roof --out "$out/r3"
[ ! -e "$out/r3" ] || fail "a refused geometry or part left output: $(ls "$out/r3")"
expect_refusal "--reference-speed and --reference-length go together" \
  --geometry "$examples/channel_flow.toml" --reference-speed 1 --out "$out/r4"
expect_refusal "--pressure-stabilisation = -1" --geometry "$examples/channel_flow.toml" \
  --pressure-stabilisation -1 --out "$out/r5"
expect_refusal "--wall-pressure-smoothing = 2: applies only with --pressure-stabilisation > 0 or --t-end > 0" \
  --geometry "$examples/channel_flow.toml" --pressure-stabilisation 0 --wall-pressure-smoothing 2 \
  --out "$out/r6"
expect_refusal "--wake-axis takes x0,y0,x1,y1 .4 numbers., not 3" \
  --geometry "$examples/channel_flow.toml" --wake-axis 0.1,0.5,1.9 --out "$out/r7"
echo "expect_flow: ok"
