#!/usr/bin/env bash
# Instructions per kernel call, counted by valgrind's callgrind (repeatable, unlike time):
# each kernel runs N1 and N2 times; (I(N2) - I(N1)) / (N2 - N1) removes set-up and
# start-up costs. Usage: scripts/instructions.sh <program> [kernel ...]
# e.g. scripts/instructions.sh build-bench/bench/delta_instructions (scripts/bench.sh builds it)
set -euo pipefail
prog=$1; shift
N1=${N1:-2000}; N2=${N2:-12000}
kernels=("$@")
[ ${#kernels[@]} -eq 0 ] && mapfile -t kernels < <("$prog")
count() {
  local out; out=$(mktemp)
  valgrind --tool=callgrind --callgrind-out-file="$out" "$prog" "$1" "$2" "$3" >/dev/null 2>&1
  local total; total=$(grep -E "^(summary|totals):" "$out" | head -1 | awk '{print $2}')
  rm -f "$out"; echo "$total"
}
printf "%-30s %12s %12s\n" kernel double float
for k in "${kernels[@]}"; do
  row=$(printf "%-30s" "$k")
  for s in double float; do
    a=$(count "$k" "$s" "$N1"); b=$(count "$k" "$s" "$N2")
    row+=$(awk -v a="$a" -v b="$b" -v n1="$N1" -v n2="$N2" 'BEGIN{printf " %12.0f", (b - a) / (n2 - n1)}')
  done
  echo "$row"
done
