#!/usr/bin/env bash
# Builds the libFuzzer targets with Clang under ASan + UBSan (build-fuzz/) and runs each for
# FUZZ_SECONDS (default 60) from its committed seed corpus (fuzz/corpus/<name>/). A crash, a
# sanitizer report, a leak, a timeout (10 s per input) or an input using more than 2 GB fails
# the run; the input that did it is written to build-fuzz/artifacts/ — add it to the corpus,
# where the <name>_corpus CTest test replays it from then on.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
source scripts/sanitized-cmake-args.sh
# FUZZ_BUILD_DIR=build-asan reuses the sanitized test tree (the same arguments): CI builds once.
build_dir=${FUZZ_BUILD_DIR:-build-fuzz}
seconds=${FUZZ_SECONDS:-60}
cmake -S . -B "$build_dir" "${sanitized_cmake_args[@]}" > /dev/null
fuzzers=(run_config trajectory study_grid compare_suite mjcf)
cmake --build "$build_dir" -j "$(nproc)" --target "${fuzzers[@]/%/_fuzzer}"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export LSAN_OPTIONS=suppressions=$PWD/.ci/lsan.supp:print_suppressions=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
mkdir -p "$build_dir/artifacts"
for f in "${fuzzers[@]}"; do
  work="$build_dir/corpus/$f"
  mkdir -p "$work"
  echo "fuzz: $f for ${seconds} s"
  log="$build_dir/$f.log"
  status=0
  "$build_dir/fuzz/${f}_fuzzer" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$build_dir/artifacts/${f}-" \
    "$work" "fuzz/corpus/$f" > "$log" 2>&1 || status=$?
  grep -E '^(stat::number_of_executed_units|stat::peak_rss_mb|INFO: seed corpus)' "$log" || true
  if [ "$status" -ne 0 ]; then
    tail -n 60 "$log" >&2
    echo "fuzz: $f failed (exit $status); the input is in $build_dir/artifacts/" >&2
    exit 1
  fi
done
