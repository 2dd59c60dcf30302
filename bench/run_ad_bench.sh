#!/usr/bin/env bash
# Runs stride_bench_ad once per (function, size), each in a fresh process, merges the JSON into
# bench/results/<machine>_stride_bench_ad.json and prints time(stride) / time(ADOL-C).
#
# Why one process per function: ADOL-C 2.7 keeps its location store from earlier tapes, and a
# tape recorded after a large one sweeps arrays sized by the largest location ever used — the
# PRR-like N = 200 Hessian went from 7-11 ms alone to 2 s after the n = 1e5 Rosenbrock tapes.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${BENCH_BIN:-build/bench/stride_bench_ad}
machine=${MACHINE:-cpp}
out=bench/results/${machine}_stride_bench_ad.json
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
i=0
# Fn codes as in ad_bench.cpp: 0 Rosenbrock, 1 RosenbrockResiduals, 2 BandedTrig, 3 PrrStages.
for case in 0/1000 0/10000 0/100000 1/1000 1/10000 1/100000 2/10000 3/200 3/2000; do
  i=$((i + 1))
  "$OLDPWD/$bin" --benchmark_filter="/${case}\$" --benchmark_out="part$i.json" \
    --benchmark_out_format=json "$@" | grep -E '^(BM_|\s*$)' || true
  rm -f ADOLC-*.tap
done
cd "$OLDPWD"
python3 bench/merge_results.py "$work"/part*.json > "$out"
echo "wrote $out"
