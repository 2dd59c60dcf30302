#!/usr/bin/env bash
# Builds everything with AddressSanitizer + UndefinedBehaviorSanitizer (build-asan/, Clang; the
# same tree holds the fuzzers, which scripts/run-fuzzers.sh runs from it with
# FUZZ_BUILD_DIR=build-asan) and runs the whole CTest suite there: ad, problem, backends,
# strategies, apps (whose tests drive the sanitized `stride` binary) and the fuzz corpora. Any
# report fails the run. Leaks are checked too, with the third-party libraries' own at-exit
# allocations suppressed (.ci/lsan.supp).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
source scripts/sanitized-cmake-args.sh
build_dir=${ASAN_BUILD_DIR:-build-asan}
cmake -S . -B "$build_dir" "${sanitized_cmake_args[@]}" > /dev/null
cmake --build "$build_dir" -j "$(nproc)"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
export LSAN_OPTIONS=suppressions=$PWD/.ci/lsan.supp:print_suppressions=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# Under the sanitizers our code runs ~9x slower. Left out here, to keep CI well under 30 minutes:
# the few tests that repeat full solves at sizes no memory check needs (the N = 200 reference at
# three slopes, bit-identical repeats, whole studies, every backend x size x start, SLSQP's dense
# workspace, the examples' gait and MPC runs, the real two-thread race); every code path they
# take is also taken, at smaller sizes, by tests that run here (the hopper's MJCF model and a
# periodic tree in mjcf_test and periodic_test, a real race in Study.ARaceCellIsJudged...).
heavy='^(Ipopt\.TheReferenceProblem|Ipopt\.TwoSolves|Study\.(ResultsDoNot|Repeated|ASlopeSweep)|'
heavy+='Compare\.EveryStart|Continuation\.EveryWarmStartModeRuns|PrrN40\.Slsqp|'
heavy+='WarmStart\.AnotherGrid|SolveCommand\.AContinuationWithPredicted|'
heavy+='Examples\.(TheHopper|StrideMpcDrivesTheHopper)|Race\.TheRealRace|'
heavy+='StudyEnsemble\.AStudyOfEnsemblesIsTheSame)'
ctest --test-dir "$build_dir" --output-on-failure -j "$(nproc)" --timeout 900 -E "$heavy"
