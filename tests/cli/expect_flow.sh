#!/usr/bin/env bash
# meshfree flow on plane Poiseuille flow (examples/geometry/channel_flow.toml), which RBF-FD
# reproduces exactly on any nodes: the floor's drag 1.2 and lift -2.4 from the traction, the
# probes' pressure difference 1.2, each to 1e-8; bad input (no [boundary], a scalar's condition,
# an unknown force part, a reference speed without a length) refused with exit 2.
# Usage: expect_flow.sh EXE OUT
set -u
exe=$1 out=$2
examples=$(dirname "$0")/../../examples/geometry
rm -rf "$out"
mkdir -p "$out"
fail() { echo "expect_flow: $*"; exit 1; }

"$exe" flow --geometry "$examples/channel_flow.toml" --nu 0.1 --force-part floor \
  --probes 0.5,0.5,1.5,0.5 --out "$out/channel" >"$out/channel.log" 2>&1 ||
  fail "the channel failed: $(cat "$out/channel.log")"
/usr/bin/python3 - "$out/channel/summary.json" <<'P' || fail "the channel's figures are off"
import json, sys
s = json.load(open(sys.argv[1]))
m = s["metrics"]
assert s["status"] == "ok", s["status"]
assert m["newton"]["converged"], m["newton"]
for key, exact in (("drag", 1.2), ("lift", -2.4), ("pressure_difference", 1.2)):
    assert abs(m[key] - exact) < 1e-8, (key, m[key], exact)
print("expect_flow: channel drag", m["drag"], "lift", m["lift"], "dp", m["pressure_difference"])
P
[ -s "$out/channel/flow_0000.vtu" ] || fail "no flow_0000.vtu"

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
echo "expect_flow: ok"
