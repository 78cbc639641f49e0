#!/usr/bin/env bash
# A run repeated from the run.toml it wrote (meshfree <case> --config <out>/run.toml) computes the
# same fields: every frame of the repeat equals the first run's byte for byte (heat and
# burgers1d-adaptive with non-default options), and a file with an unknown key, another case's
# section or a non-decimal number exits 2.
# Usage: expect_config_rerun.sh EXE OUT
set -u
exe=$1 out=$2
rm -rf "$out"
mkdir -p "$out"
fail() { echo "expect_config_rerun: $*"; exit 1; }
check_case() {
  local case=$1; shift
  "$exe" "$case" "$@" --threads 1 --out "$out/$case.a" >/dev/null 2>"$out/err" || fail "$case first run failed: $(cat "$out/err")"
  [ -s "$out/$case.a/run.toml" ] || fail "$case wrote no run.toml"
  "$exe" "$case" --config "$out/$case.a/run.toml" --out "$out/$case.b" >/dev/null 2>"$out/err" ||
    fail "$case repeat failed: $(cat "$out/err")"
  local frames=0
  for f in "$out/$case.a"/*.vtu; do
    cmp -s "$f" "$out/$case.b/$(basename "$f")" || fail "$case: $(basename "$f") differs in the repeat"
    frames=$((frames + 1))
  done
  [ "$frames" -ge 2 ] || fail "$case wrote $frames frames"
  echo "expect_config_rerun: $case repeated ($frames frames identical)"
}
check_case heat --n 17 --method rbf-fd --scheme rk4 --times 0.01,0.03
check_case burgers1d-adaptive --n0 17 --max-levels 3 --method gsph --kernel W3 --times 0.1,0.3
expect_exit2() {
  "$exe" heat --config "$1" --out "$out/bad" >/dev/null 2>"$out/err"
  local rc=$?
  [ "$rc" -eq 2 ] || fail "--config $(cat "$1" | tr '\n' ' ') exited $rc, expected 2"
}
printf '[heat]\nfrobnicate = 1\n' >"$out/unknown.toml"; expect_exit2 "$out/unknown.toml"
printf '[cavity]\nn = 17\n' >"$out/other.toml"; expect_exit2 "$out/other.toml"
printf '[heat]\nn = 0x10\n' >"$out/hex.toml"; expect_exit2 "$out/hex.toml"
expect_exit2 "$out/missing.toml"
echo "expect_config_rerun: ok"
