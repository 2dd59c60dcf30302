#!/bin/bash
# Issue M's scenario table: `stride mpc` on the PRR at pi/30 (50 Hz, a 1.5 s horizon of 150
# intervals, the mpc defaults) in five scenarios, each over 8 instances (the slope times
# 1 + k 1e-12 and the noise seed k + 1, k = 0..7), into OUT/<scenario>/k<k>/; then
#   python3 bench/mpc_table.py OUT
# Usage: bench/mpc_scenarios.sh BIN OUT [EXTRA ARGS...]   (a finished run is kept)
set -euo pipefail
bin=$1; out=$2; shift 2
mkdir -p "$out"
scenario_args() {  # the --set arguments of scenario $1, one per line
  case $1 in
    nominal) ;;
    mass+20%) printf '%s\n' --set mpc.plant.mass_scale=1.2 ;;
    slope+0.02) printf '%s\n' --set mpc.plant.slope_offset=0.02 ;;
    push15Ns) printf '%s\n' --set 'mpc.pushes=[{time: 2, link: 0, impulse: [15, 0]}]' ;;
    noise) printf '%s\n' --set mpc.noise.q=0.001 --set mpc.noise.qd=0.01 ;;
  esac
}
for name in nominal mass+20% slope+0.02 push15Ns noise; do
  mapfile -t args < <(scenario_args "$name")
  for k in 0 1 2 3 4 5 6 7; do
    dir="$out/$name/k$k"
    [ -f "$dir/summary.json" ] && continue
    slope=$(python3 -c "import math; print(repr(math.pi / 30 * (1 + $k * 1e-12)))")
    if ! "$bin" mpc --quiet --no-pictures --set problem.slope="$slope" --set mpc.seed=$((k + 1)) \
        "${args[@]}" "$@" --out "$dir" > "$out/$name.k$k.log" 2>&1; then
      echo "$name k$k: exit $? (see $out/$name.k$k.log)"
    fi
  done
done
