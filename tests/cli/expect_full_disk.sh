#!/usr/bin/env bash
# Write failures on a full disk (a 300 KB tmpfs): every case that runs out of space exits 3
# naming the file and "No space left on device", never says "ok", leaves no temporary file, and
# every frame its .pvd names is there. Skipped (exit 77) where a tmpfs cannot be mounted.
# Usage: expect_full_disk.sh EXE DIR
set -u
exe=$1 dir=$2
mkdir -p "$dir"
mountpoint -q "$dir" && umount "$dir"
mount -t tmpfs -o size=300k tmpfs "$dir" 2>/dev/null || { echo "expect_full_disk: cannot mount a tmpfs here: skipped"; exit 77; }
trap 'umount "$dir"' EXIT
fail() { echo "expect_full_disk: $*"; exit 1; }
n=0
for args in "cavity --re 100 --n 33 --solver march --vtk-interval 1" "burgers1d-adaptive" "burgers3d --n 15 --times 0.1,0.2" \
            "poiseuille --re 100 --n 21" "natconv --n 33 --solver march --vtk-interval 0.01" "burgers2d-adaptive --times 0.1,0.2"; do
  rm -rf "${dir:?}"/*
  # shellcheck disable=SC2086
  "$exe" $args --out "$dir/run" >/dev/null 2>"$dir/../full_disk.err"
  rc=$?
  [ "$rc" -eq 3 ] || fail "$args: exit $rc, expected 3"
  grep -q "No space left on device" "$dir/../full_disk.err" || fail "$args: $(cat "$dir/../full_disk.err")"
  grep -q '"status": "ok"' "$dir/run/summary.json" 2>/dev/null && fail "$args: summary.json says ok"
  ls -A "$dir/run" | grep -q '^\.tmp-' && fail "$args: temporary files left"
  for pvd in "$dir"/run/*.pvd; do
    [ -f "$pvd" ] || continue
    for f in $(sed -n 's/.*file="\([^"]*\)".*/\1/p' "$pvd"); do [ -s "$dir/run/$f" ] || fail "$args: frame $f missing"; done
  done
  n=$((n + 1))
done
echo "expect_full_disk: $n write failures caught"
