#!/usr/bin/env bash
# The default (portable) build against one with -march=native, in one invocation: wall time of
# the same runs with each binary, and the ratio. Builds the native variant in build-native/
# unless given.
# Usage: benchmarks/march_native.sh [PORTABLE_BUILD [NATIVE_BUILD [OUT]]]
#   defaults: build, build-native (configured with -DMESHFREE_NATIVE=ON), runs/bench-march-native
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(dirname "$here")
portable=${1:-$root/build} native=${2:-$root/build-native} out=${3:-$root/runs/bench-march-native}
if [ ! -x "$native/meshfree" ]; then
  cmake -S "$root" -B "$native" -DMESHFREE_NATIVE=ON -DMESHFREE_BUILD_TESTS=OFF >/dev/null
  cmake --build "$native" -j2 --target meshfree >/dev/null
fi
mkdir -p "$out"
# Copies: a rebuild during the benchmark must not change the binaries under it.
cp "$portable/meshfree" "$out/meshfree-portable"
cp "$native/meshfree" "$out/meshfree-native"
. "$here/timed_run.sh"
runs=(
  "burgers3d21 burgers3d --n 21 --method rbf-fd --nu 0.25 --times 0.05 --threads 2"
  "burgers3d41 burgers3d --n 41 --method rbf-fd --nu 0.05 --times 0.02 --threads 2"
  "cavity65 cavity --re 100 --n 65 --method rbf-fd --threads 2"
  "heat81 heat --n 81 --method gsph --times 0.05 --threads 2"
)
printf "%-12s %12s %12s %8s\n" run portable_s native_s ratio
for entry in "${runs[@]}"; do
  read -r name args <<<"$entry"
  exe=$out/meshfree-portable; timed_run march_native.sh "$name-portable" $args
  exe=$out/meshfree-native; timed_run march_native.sh "$name-native" $args
  p=$(cut -d' ' -f1 "$out/$name-portable.time") n=$(cut -d' ' -f1 "$out/$name-native.time")
  printf "%-12s %12s %12s %8.2f\n" "$name" "$p" "$n" "$(awk -v a="$p" -v b="$n" 'BEGIN { print a / b }')"
done
