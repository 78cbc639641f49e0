#!/usr/bin/env bash
# Checks that every C++ source is formatted by the project's .clang-format (Google style,
# 100-character lines). Exits 77 (a skipped test) when clang-format is not installed.
set -euo pipefail
cd "${1:-$(dirname "$0")/..}"
command -v clang-format >/dev/null || { echo "check_format: clang-format not installed"; exit 77; }
mapfile -t files < <(find core adapt output problems app tests benchmarks examples python \
  -name '*.cpp' -o -name '*.hpp' 2>/dev/null | sort)
report=$(mktemp)
trap 'rm -f "$report"' EXIT
if clang-format --dry-run --Werror "${files[@]}" 2>"$report"; then
  echo "check_format: ${#files[@]} files formatted"
else
  grep -o '^[^:]*\.[ch]pp' "$report" | sort -u | sed 's/^/not formatted: /'
  echo "apply: clang-format -i <file>"
  exit 1
fi
