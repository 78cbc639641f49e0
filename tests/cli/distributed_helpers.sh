# Helpers the distributed CLI tests (expect_distributed*.sh) source: mpi (mpirun with a
# time limit, oversubscribed), compare (two runs' CSV numbers) and fields (two runs' VTK point
# fields), after a clean output folder $out and the environment mpirun needs (as root too).
# They call fail, which the sourcing script defines.
command -v mpirun >/dev/null || fail "no mpirun (Debian's openmpi-bin comes with petsc-dev)"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=1
rm -rf "$out"
mkdir -p "$out"
mpi() { timeout 300 mpirun --oversubscribe -np "$@"; }
compare() {  # compare DIR1 DIR2 FILE [TOL] [FLOOR]: every number within TOL (1e-10) of max(|x|, |y|, FLOOR (1e-4))
  /usr/bin/python3 - "$1/$3" "$2/$3" "${4:-1e-10}" "${5:-1e-4}" <<'P' || fail "$3 differs between $1 and $2"
import csv, sys
def rows(p):
    return [r for r in csv.reader(open(p)) if r and not r[0].startswith("#")]
a, b = rows(sys.argv[1]), rows(sys.argv[2])
assert len(a) == len(b) and len(a) > 2, (len(a), len(b))
worst = 0.0
for ra, rb in zip(a[1:], b[1:]):
    for x, y in zip(ra, rb):
        if x == y: continue
        x, y = float(x), float(y)
        worst = max(worst, abs(x - y) / max(abs(x), abs(y), float(sys.argv[4])))
print(f"{sys.argv[1].split('/')[-1]}: {len(a) - 1} rows, largest relative difference {worst:.2e}")
sys.exit(0 if worst <= float(sys.argv[3]) else 1)
P
}
fields() {  # fields A B NAME: the field NAME of the VTK files A and B agrees to 1e-10 at every node
  /usr/bin/python3 "$(dirname "$0")/vtu_fields.py" "$1" "$2" "$3" 1e-10 || fail "$3 of $1 and $2 differ"
}
