#!/usr/bin/env bash
# Operator build time per node for GSPH-W4, MQ-RBF (3dx) and RBF-FD in 2D (81^2) and 3D (41^3),
# all operators. The baseline in the same invocation is the neighbour search + stencils alone
# (search_s), so each line's weights_s / search_s is a ratio measured on the same machine state.
# Usage: benchmarks/operator_build.sh [build-dir]
set -euo pipefail
build=${1:-build}
for dim_n in "2 81" "3 41"; do
  set -- $dim_n
  for m in gsph rbf rbf-fd; do
    "$build/bench_operators" --dim "$1" --n "$2" --method "$m"
  done
done
