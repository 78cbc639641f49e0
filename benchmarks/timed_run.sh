# Sourced by the benchmark scripts: timed_run SCRIPT NAME ARGS... runs "$exe" ARGS --no-vtk
# --out "$out/NAME" with its log in $out/NAME.log and "wall_s peak_kB" in $out/NAME.time; a
# failed run prints its last lines and exits 3. Needs $exe and $out.
timed_run() {
  local script=$1 name=$2
  shift 2
  /usr/bin/time -f "%e %M" -o "$out/$name.time" "$exe" "$@" --no-vtk --out "$out/$name" >"$out/$name.log" 2>&1 ||
    { echo "$script: $name failed:" >&2; tail -5 "$out/$name.log" >&2; exit 3; }
}
