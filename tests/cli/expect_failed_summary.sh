#!/usr/bin/env bash
# A run that fails outside its solve phase still ends its summary.json with the true status: a
# Newton cavity whose first frame cannot be written (a folder stands at its name) exits 3, and
# summary.json says "failed" with the error naming that file (it was left at "running"), and it
# records the options the run was given (they were empty).
# Usage: expect_failed_summary.sh EXE OUT
set -u
exe=$1 out=$2
rm -rf "$out"
mkdir -p "$out/cavity_0000.vtu"
touch "$out/cavity_0000.vtu/blocker"
fail() { echo "expect_failed_summary: $*"; exit 1; }
"$exe" cavity --re 100 --n 17 --out "$out" >"$out.log" 2>&1
rc=$?
[ $rc -eq 3 ] || fail "exit $rc, not 3: $(tail -3 "$out.log")"
/usr/bin/python3 - "$out/summary.json" <<'P' || fail "summary.json: $(cat "$out/summary.json")"
import json, sys
s = json.load(open(sys.argv[1]))
assert s["status"] == "failed", s["status"]
assert "cavity_0000.vtu" in s["error"], s["error"]
o = s["options"]
assert o["re"] == "100" and o["n"] == "17" and o["solver"] == "newton", o
P
echo "expect_failed_summary: ok"
