#!/usr/bin/env bash
# The lid-driven cavity solved by Newton on 2 and 3 processes (issue 15): one distributed
# system whose Jacobian is an MPIAIJ matrix factorised by MUMPS. At Re 1000 on 33^2, with
# GSPH-W3 (the default) and RBF-FD, u, v, p and the vorticity at every node, both centreline
# profiles and the deviations from Ghia and Erturk equal the 1-process run's to 1e-10
# (relative); so does a grid sequence 21^2 -> 41^2 (the coarse state moved across processes);
# summary.json records the processes; the progress is printed once. --solver march under
# mpirun exits 2, naming the option.
# Usage: expect_distributed_cavity.sh EXE OUT
set -u
exe=$1 out=$2
fail() { echo "expect_distributed_cavity: $*"; exit 1; }
. "$(dirname "$0")/distributed_helpers.sh"
same_run() {  # same_run A B: fields, profiles and deviations of runs A and B agree
  for f in u v p vorticity; do fields "$1/cavity_0000.vtu" "$2/cavity_0000.pvtu" "$f"; done
  compare "$1" "$2" centerline_u.csv
  compare "$1" "$2" centerline_v.csv
  /usr/bin/python3 - "$1/summary.json" "$2/summary.json" <<'P' || fail "the summaries of $1 and $2 disagree"
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:])
p = b["processes"]
assert a["status"] == b["status"] == "ok", (a["status"], b["status"])
assert sum(p["owned_nodes"]) == b["parameters"]["nodes"] == a["parameters"]["nodes"], p
assert len(p["owned_nodes"]) == p["count"] > 1 and all(h > 0 for h in p["halo_nodes"]), p
for da, db in zip(a["metrics"]["deviation"], b["metrics"]["deviation"]):
    for k in ("max_abs_u", "max_abs_v"):
        assert abs(da[k] - db[k]) <= 1e-10 * abs(da[k]), (k, da[k], db[k])
na, nb = a["metrics"]["newton"], b["metrics"]["newton"]
print("deviations", [(d["max_abs_u"], d["max_abs_v"]) for d in b["metrics"]["deviation"]],
      "Newton steps", na["newton_iterations"], nb["newton_iterations"], "processes", p["owned_nodes"], p["halo_nodes"])
P
}
for method in gsph rbf-fd; do
  args=(cavity --n 33 --re 1000 --method "$method" --threads 1)
  "$exe" "${args[@]}" --out "$out/$method.1" >/dev/null 2>"$out/err" || fail "$method on 1 process: $(cat "$out/err")"
  mpi 2 "$exe" "${args[@]}" --out "$out/$method.2" >"$out/log" 2>"$out/err" || fail "$method on 2 processes: $(cat "$out/err")"
  same_run "$out/$method.1" "$out/$method.2"
  [ "$(grep -c 'parameter 1000 ' "$out/log")" -eq 1 ] || fail "$method: the progress is not printed once: $(cat "$out/log")"
done
mpi 3 "$exe" cavity --n 33 --re 1000 --method rbf-fd --threads 1 --out "$out/rbf-fd.3" >/dev/null 2>"$out/err" ||
  fail "rbf-fd on 3 processes: $(cat "$out/err")"
same_run "$out/rbf-fd.1" "$out/rbf-fd.3"
args=(cavity --n 41 --newton-coarsest 21 --re 400 --threads 1)
"$exe" "${args[@]}" --out "$out/sequence.1" >/dev/null 2>"$out/err" || fail "the grid sequence on 1 process: $(cat "$out/err")"
mpi 2 "$exe" "${args[@]}" --out "$out/sequence.2" >"$out/log" 2>"$out/err" ||
  fail "the grid sequence on 2 processes: $(cat "$out/err")"
grep -q "newton 21^2" "$out/log" && grep -q "newton 41^2" "$out/log" || fail "no grid sequence 21^2 -> 41^2: $(cat "$out/log")"
same_run "$out/sequence.1" "$out/sequence.2"
mpi 2 "$exe" cavity --n 33 --solver march --out "$out/march" >/dev/null 2>"$out/err"
rc=$?
[ "$rc" -eq 2 ] && [ "$(grep -c 'invalid parameter --solver = march' "$out/err")" -eq 1 ] ||
  fail "--solver march under mpirun exited $rc: $(cat "$out/err")"
echo "expect_distributed_cavity: ok"
