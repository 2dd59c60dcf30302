#!/bin/bash
# The zero-pivot comparison of docs/experiments.md (issue K) as `stride study` runs: for each
# tolerance Z, the single stage at N = 10-80 (4 instances per slope) and N = 200 (16), and auto
# at N = 200 (16), into OUT/Z/{N<N>,auto200}/; then
#   python3 bench/zero_pivot_table.py 1e-20=OUT/1e-20 1e-16=OUT/1e-16 1e-13=OUT/1e-13
# Usage: bench/zero_pivot.sh BIN OUT Z...   (a finished run is kept)
set -euo pipefail
bin=$1; out=$2; shift 2
grids="$(dirname "$0")/grids"
run() {  # GRID DIR ARGS...
  local grid=$1 dir=$2; shift 2
  [ -f "$dir/study.json" ] && return 0
  "$bin" study --grid "$grids/$grid.yaml" --jobs 1 --out "$dir" "$@" > /dev/null
}
for z in "$@"; do
  set_z=(--set "solver.ipopt.stride_zero_pivot_tolerance=$z")
  for n in 10 15 20 25 30 40 60 80; do
    run zero_pivot "$out/$z/N$n" "${set_z[@]}" --set "problem.N=$n"
  done
  run zero_pivot "$out/$z/N200" "${set_z[@]}" --set problem.N=200 --ensemble 16
  run zero_pivot_auto "$out/$z/auto200" "${set_z[@]}" --set problem.N=200 --ensemble 16
done
