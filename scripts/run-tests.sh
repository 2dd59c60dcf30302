#!/usr/bin/env bash
# The test command: installs the Debian packages, builds, runs every test with CTest, then
# installs stride into a scratch prefix and builds a consumer project against it with
# find_package(stride).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
build_dir=${BUILD_DIR:-build}
BUILD_DIR=$build_dir scripts/build.sh
ctest --test-dir "$build_dir" --output-on-failure -j "$(nproc)"

prefix="$build_dir/install-tree"
rm -rf "$prefix" "$build_dir/consumer"
cmake --install "$build_dir" --prefix "$prefix" > /dev/null
cmake -S tests/consumer -B "$build_dir/consumer" -DCMAKE_PREFIX_PATH="$PWD/$prefix" > /dev/null
cmake --build "$build_dir/consumer" > /dev/null
"$build_dir/consumer/stride_consumer"
if [ -d "$prefix/lib/python3"*/dist-packages/stride ]; then
  # The installed Python package imports from where the install put it.
  PYTHONPATH="$(echo "$prefix"/lib/python3*/dist-packages)" /usr/bin/python3 -c \
    'import stride; print("installed stride", stride.__version__, "imports")'
fi
