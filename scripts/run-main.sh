#!/usr/bin/env bash
# The main job: the paper's reference problem (docs/problem.md: N = 200, slope pi/30, the naive
# guess, Ipopt on stride's LDLT with the exact Hessian) solved, its results and pictures written
# to out/reference/ (summary.json, trajectory.csv, trajectory.png, frames.png, animation.html,
# skeleton.csv, config.yaml). Extra arguments go to `stride solve`, e.g. --set problem.slope=0.2094.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
BUILD_DIR=${BUILD_DIR:-build} scripts/build.sh
"${BUILD_DIR:-build}/apps/stride" solve --out out/reference "$@"
