#!/usr/bin/env bash
# meshfree nodes on the example geometries: the quality figures, part counts and VTK cells
# (nodes_check.py), the same nodes for the same seed, and bad input (a geometry file that is
# not there, a shape that crosses itself, a node bound the fill would pass) refused with exit 2
# naming what is wrong, without a summary that says ok.
# Usage: expect_nodes.sh EXE OUT
set -u
exe=$1 out=$2
here=$(dirname "$0")
examples=$here/../../examples/geometry
rm -rf "$out"
mkdir -p "$out"
fail() { echo "expect_nodes: $*"; exit 1; }

for example in dfg2d keyhole sphere_in_box wedge_in_box; do
  "$exe" nodes --geometry "$examples/$example.toml" --out "$out/$example" >"$out/$example.log" 2>&1 ||
    fail "$example failed: $(cat "$out/$example.log")"
  /usr/bin/python3 "$here/nodes_check.py" "$out/$example" "$example" || exit 1
done

"$exe" nodes --geometry "$examples/dfg2d.toml" --out "$out/dfg_again" >/dev/null 2>&1 ||
  fail "the second dfg2d run failed"
cmp -s "$out/dfg2d/nodes_0000.vtu" "$out/dfg_again/nodes_0000.vtu" ||
  fail "the same seed gave other nodes"
"$exe" nodes --geometry "$examples/dfg2d.toml" --seed 2 --out "$out/dfg_seed2" >/dev/null 2>&1 ||
  fail "the seed-2 run failed"
cmp -s "$out/dfg2d/nodes_0000.vtu" "$out/dfg_seed2/nodes_0000.vtu" && fail "seed 2 gave seed 1's nodes"

subcommand=nodes
. "$(dirname "$0")/refusal_helpers.sh"
expect_refusal "geometry" --geometry "$out/none.toml" --out "$out/r1"
cat >"$out/bowtie.toml" <<'TOML'
dimension = 2
[spacing]
h = 0.05
[[shape]]
type = "polygon"
vertices = [[0.0, 0.0], [1.0, 1.0], [1.0, 0.0], [0.0, 1.0]]
name = "wall"
TOML
expect_refusal "shape 1 (polygon 'wall'): the polygon crosses itself" --geometry "$out/bowtie.toml" --out "$out/r2"
{ cat "$examples/dfg2d.toml"; printf '[boundary]\ninlet = { type = "dirichlet", value = 1 }\n'
  printf 'outlet = { type = "neumann" }\nwall = { type = "dirichlet" }\n'; } >"$out/conditions.toml"
expect_refusal "the part 'cylinder' has no condition" --geometry "$out/conditions.toml" --out "$out/r5"
[ ! -e "$out/r5" ] || fail "a refused geometry file left output: $(ls "$out/r5")"
printf 'cylinder = { type = "dirichlet" }\nbody = { type = "dirichlet" }\n' >>"$out/conditions.toml"
expect_refusal "body: no part of the domain has that name" --geometry "$out/conditions.toml" --out "$out/r6"
expect_refusal "more than 500 nodes" --geometry "$examples/dfg2d.toml" --max-nodes 500 --out "$out/r3"
grep -q '"status": "ok"' "$out/r3/summary.json" 2>/dev/null && fail "a refused fill recorded ok"
expect_refusal "--candidates = -3" --geometry "$examples/dfg2d.toml" --candidates -3 --out "$out/r4"
echo "expect_nodes: ok"
