# Sourced by the CLI tests: expect_refusal MESSAGE OPTIONS... runs "$exe" "$subcommand" with
# the options and fails (through the script's fail) unless it exits 2 with MESSAGE in its
# output. Needs $exe, $subcommand, $out and fail.
expect_refusal() {
  local message=$1
  shift
  "$exe" "$subcommand" "$@" >"$out/refused.log" 2>&1
  local rc=$?
  [ $rc -eq 2 ] || fail "exit $rc, not 2, for $*: $(cat "$out/refused.log")"
  grep -q -- "$message" "$out/refused.log" || fail "no '$message' for $*: $(cat "$out/refused.log")"
}
