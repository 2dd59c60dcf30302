#!/usr/bin/env bash
# The main job. Until the solver lands (issue C) it is the AD demonstration: the derivatives of
# the PRR-like transcription at N = 200, checked against finite differences and timed; results
# in out/ad-demo/ad_demo.json. Extra arguments go to `stride ad-demo`.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
STRIDE_BUILD_ARGS=${STRIDE_BUILD_ARGS:-}
BUILD_DIR=${BUILD_DIR:-build} scripts/build.sh $STRIDE_BUILD_ARGS
"${BUILD_DIR:-build}/apps/stride" ad-demo --out out/ad-demo "$@"
