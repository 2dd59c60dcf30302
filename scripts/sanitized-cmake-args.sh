# The CMake arguments of the sanitized tree (sourced by run-sanitized-tests.sh and
# run-fuzzers.sh, so that one tree serves both): Clang, for libFuzzer; ASan + UBSan; the
# fuzzers; -O1 -g1, which compiles in half the time of -O2 -g (measured on the heaviest test
# files: 18 s against 35 s) and keeps the line tables a report needs. No Python module: an
# ASan-instrumented extension needs the runtime preloaded into the interpreter, and the module's
# C++ is the libraries the sanitized C++ tests already cover.
sanitized_cmake_args=(
  -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG"
  -DSTRIDE_SANITIZE=ON -DSTRIDE_BUILD_FUZZERS=ON -DSTRIDE_BUILD_BENCH=OFF
  -DSTRIDE_BUILD_PYTHON=OFF
)
