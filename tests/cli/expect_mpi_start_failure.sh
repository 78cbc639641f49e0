#!/usr/bin/env bash
# A run started without mpirun in which MPI cannot start (Open MPI told to use a component that
# does not exist) exits 1 with one line saying so, instead of Open MPI's report, and writes no
# output; with MESHFREE_MPI_REPORT=1 the whole report is printed.
# Usage: expect_mpi_start_failure.sh EXE OUT
set -u
exe=$1 out=$2
rm -rf "$out"
mkdir -p "$out"
fail() { echo "expect_mpi_start_failure: $*"; exit 1; }

OMPI_MCA_pml=bogus "$exe" heat --n 11 --times 0.01 --out "$out/run" >"$out/stdout" 2>"$out/stderr"
rc=$?
[ $rc -eq 1 ] || fail "exit $rc, not 1: $(cat "$out/stderr")"
# The line comes from the watcher process, which outlives the run by a moment.
for _ in $(seq 50); do [ -s "$out/stderr" ] && break; sleep 0.1; done
sleep 0.2
lines=$(wc -l <"$out/stderr")
[ "$lines" -eq 1 ] || fail "$lines lines on stderr, not 1: $(cat "$out/stderr")"
# Open MPI's help text ("A requested component was not found") when its daemon delivers it
# before the process dies, or its generic block with the failed component's details when that
# one alone arrives, else its own "*** An error occurred in MPI_Init" line.
grep -Eq '^meshfree: MPI could not start \(exit 1\): Open MPI says "(A requested component was not found|It looks like MPI_INIT failed[^"]*mca_pml_base_open\(\) failed|An error occurred in MPI_Init|[^"]*ORTE_ERROR_LOG)' \
  "$out/stderr" || fail "the line does not say why: $(cat "$out/stderr")"
[ ! -e "$out/run" ] || fail "the run wrote output: $(ls "$out/run")"

MESHFREE_MPI_REPORT=1 OMPI_MCA_pml=bogus "$exe" heat --n 11 --times 0.01 --out "$out/run" \
  >/dev/null 2>"$out/report"
for _ in $(seq 50); do [ -s "$out/report" ] && break; sleep 0.1; done
sleep 0.2
[ "$(wc -l <"$out/report")" -gt 1 ] && ! grep -q "MPI could not start" "$out/report" ||
  fail "MESHFREE_MPI_REPORT=1 gave no report: $(cat "$out/report")"

# A run that starts passes the start-up's text on and says nothing of its own.
"$exe" heat --n 11 --times 0.01 --out "$out/ok" >"$out/ok.log" 2>&1 || fail "a plain run failed"
if grep -q "MPI could not start" "$out/ok.log"; then fail "a run that started says it could not"; fi
echo "expect_mpi_start_failure: ok"
