#!/bin/bash
# Solves the reference problem at the spec slopes, 4 instances each (16 at N = 200; the slope
# times 1 + k 1e-12), one stride solve per instance into OUTDIR/N<N>_<slope>_<k>/: the raw
# material of bench/zero_pivot_table.py. Example (issue K, the zero-pivot tolerance):
#   bench/collect_solves.sh build/apps/stride /tmp/zt1e-13 single \
#     "--set solver.ipopt.stride_zero_pivot_tolerance=1e-13" 10 15 20 25 30 40 60 80 200
# Usage: bench/collect_solves.sh BIN OUTDIR STRATEGY "EXTRA ARGS" N...  (an existing result is kept)
bin=$1; root=$2; strat=$3; extra=$4; shift 4
for N in "$@"; do
  ninst=4; [ "$N" = 200 ] && ninst=16
  for base in 0.05235987755982988 0.10471975511965977 0.20943951023931953; do
    for k in $(seq 0 $((ninst-1))); do
      s=$(python3 -c "print(repr($base*(1+$k*1e-12)))")
      d=$root/N${N}_${base:0:6}_$k
      [ -f $d/summary.json ] && continue
      $bin solve "$(dirname "$0")/../examples/reference.yaml" --strategy $strat --set problem.N=$N --set problem.slope=$s $extra --out $d --quiet --no-pictures > /dev/null 2>&1
    done
  done
done
