#!/bin/bash
# One strategy on 8 instances of a slope (slope * (1 + 1.25e-13 k), k = 0..7): a solve is one
# draw from a heavy tail, so a strategy is judged on the ensemble. One line per instance:
#   label strategy slope k converged iterations wall_s objective
# Usage: bench/strategy_ensemble.sh LABEL STRATEGY DIVISOR [stride solve options...]
#   e.g. bench/strategy_ensemble.sh mumps two-stage 30 --set solver.ipopt.linear_solver=mumps
set -euo pipefail
label=$1 strategy=$2 divisor=$3
shift 3
root=$(cd "$(dirname "$0")/.." && pwd)
stride=${STRIDE_EXE:-$root/build/apps/stride}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for k in 0 1 2 3 4 5 6 7; do
  slope=$(python3 -c "import math; print(repr(math.pi / $divisor * (1 + 1.25e-13 * $k)))")
  out=$work/$k
  "$stride" solve --quiet --no-pictures --strategy "$strategy" --out "$out" \
    --set problem.slope="$slope" "$@" > /dev/null 2>&1 || true
  python3 - "$out/summary.json" "$label" "$strategy" "$divisor" "$k" <<'PY'
import json, sys
path, label, strategy, divisor, k = sys.argv[1:]
s = json.load(open(path))
iterations = s.get("iterations", s.get("total_iterations"))
wall = s.get("wall_s", s.get("total_wall_s", 0))
print(label, strategy, "pi/" + divisor, k, s.get("converged"), iterations, round(wall, 2),
      round(s.get("objective", 0), 4))
PY
done
