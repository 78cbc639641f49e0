#!/usr/bin/env bash
# Every bad input of tests/cli/bad_inputs.txt for one case: exit 2 within 60 s, and a message that
# names the option and the value; counts those that also state the valid range or choices.
# Usage: expect_bad_inputs.sh EXE OUT CASE
set -u
exe=$1 out=$2 case=$3
table=$(dirname "$0")/bad_inputs.txt
case $case in
  derivative-study) base=(--n 9) ;;
  heat) base=(--n 11 --times 0.001) ;;
  burgers3d) base=(--n 7 --times 0.01) ;;
  burgers1d-adaptive) base=(--n0 17 --max-levels 1 --times 0.01) ;;
  burgers2d-adaptive) base=(--n0 9 --max-levels 1 --times 0.01) ;;
  burgers3d-adaptive) base=(--n0 5 --max-levels 1 --times 0.01) ;;
  poiseuille) base=(--n 9 --re 100) ;;
  cavity) base=(--n 13 --re 100) ;;
  natconv) base=(--n 13) ;;
  flow) base=(--geometry "$(dirname "$0")/../../examples/geometry/channel_flow.toml" --nu 0.1 --t-end 0.01) ;;
  *) echo "expect_bad_inputs: unknown case $case"; exit 1 ;;
esac
rm -rf "$out"
mkdir -p "$out"
total=0 named=0 ranged=0 failures=0
while read -r c opt value; do
  [ "$c" = "$case" ] || continue
  args=()
  for ((k = 0; k < ${#base[@]}; k += 2)); do  # the base without the option under test
    [ "${base[k]}" = "$opt" ] || args+=("${base[k]}" "${base[k + 1]}")
  done
  [ "$opt" = --out ] || args+=(--out "$out/run")
  timeout 60 "$exe" "$case" "${args[@]}" "$opt" "$value" >/dev/null 2>"$out/err"
  rc=$?
  msg=$(head -3 "$out/err")
  total=$((total + 1))
  shown=$value
  [ "$value" = -1e300 ] && shown=-1e+300
  if [ "$rc" -ne 2 ]; then
    echo "FAIL $case $opt $value: exit $rc: $msg"
    failures=$((failures + 1))
  elif ! grep -qF -- "${opt#--}" <<<"$msg" || ! { grep -qiF -- "$value" <<<"$msg" || grep -qiF -- "$shown" <<<"$msg"; }; then
    echo "FAIL $case $opt $value: the message does not name the option and the value: $msg"
    failures=$((failures + 1))
  else
    named=$((named + 1))
    grep -qE 'must be|in \[|in \{|not in|expected|one of|an integer|>=|<=|> [0-9]|not a|is not|no checkpoint|not readable|could not be converted|choose' <<<"$msg" &&
      ranged=$((ranged + 1))
  fi
done < <(grep -v '^#' "$table")
echo "expect_bad_inputs $case: $total inputs, $named exit 2 naming option and value, $ranged of them with the valid range or choices"
[ "$total" -gt 0 ] && [ "$failures" -eq 0 ]
