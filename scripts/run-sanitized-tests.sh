#!/usr/bin/env bash
# Builds everything with AddressSanitizer + UndefinedBehaviorSanitizer (build-asan/) and runs
# the whole CTest suite there: ad, problem, backends, strategies, apps (whose tests drive the
# sanitized `stride` binary) and the fuzz corpora. Any report fails the run. Leaks are checked
# too, with the third-party libraries' own at-exit allocations suppressed (.ci/lsan.supp).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
build_dir=${ASAN_BUILD_DIR:-build-asan}
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSTRIDE_SANITIZE=ON \
  -DSTRIDE_BUILD_BENCH=OFF > /dev/null
cmake --build "$build_dir" -j "$(nproc)"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
export LSAN_OPTIONS=suppressions=$PWD/.ci/lsan.supp:print_suppressions=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# Under the sanitizers our code runs ~9x slower. Left out here, to keep CI well under 30 minutes:
# the few tests that repeat full solves at sizes no memory check needs (the N = 200 reference at
# three slopes, bit-identical repeats, whole studies, every backend x size x start, SLSQP's dense
# workspace); every code path they take is also taken, at smaller sizes, by tests that run here.
heavy='^(Ipopt\.TheReferenceProblem|Ipopt\.TwoSolves|Study\.(ResultsDoNot|Repeated|ASlopeSweep)|'
heavy+='Compare\.EveryStart|Continuation\.EveryWarmStartModeRuns|PrrN40\.Slsqp|'
heavy+='WarmStart\.AnotherGrid|SolveCommand\.AContinuationWithPredicted)'
ctest --test-dir "$build_dir" --output-on-failure -j "$(nproc)" --timeout 900 -E "$heavy"
