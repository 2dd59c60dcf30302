add_executable(stride_bench_ad ad_bench.cpp)
target_include_directories(stride_bench_ad PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(stride_bench_ad PRIVATE stride::ad benchmark::benchmark)
if(ADOLC_FOUND)
  target_link_libraries(stride_bench_ad PRIVATE PkgConfig::ADOLC)
  target_compile_definitions(stride_bench_ad PRIVATE STRIDE_HAVE_ADOLC=1)
  message(STATUS "stride_bench_ad: comparing against ADOL-C ${ADOLC_VERSION}")
else()
  message(STATUS "stride_bench_ad: ADOL-C not found (libadolc-dev); stride only")
endif()

add_executable(stride_bench_problem problem_bench.cpp)
target_link_libraries(stride_bench_problem PRIVATE stride::problem benchmark::benchmark)

add_executable(stride_bench_trees tree_bench.cpp)
target_link_libraries(stride_bench_trees PRIVATE stride::config stride::backends
                      benchmark::benchmark)
target_compile_definitions(stride_bench_trees PRIVATE STRIDE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(stride_bench_solve solve_bench.cpp)
target_link_libraries(stride_bench_solve PRIVATE stride::backends benchmark::benchmark)

add_executable(stride_bench_solvers solvers_bench.cpp)
target_link_libraries(stride_bench_solvers PRIVATE stride::backends benchmark::benchmark)

# MUMPS's own C API (sequential), the competitor of stride's SparseLdlt on real KKT matrices.
find_library(STRIDE_DMUMPS_SEQ_LIBRARY dmumps_seq)
find_path(STRIDE_MUMPS_SEQ_MPI_INCLUDE_DIR mpi.h PATH_SUFFIXES mumps_seq NO_DEFAULT_PATH
          PATHS /usr/include)
if(STRIDE_DMUMPS_SEQ_LIBRARY)
  add_executable(stride_bench_kkt kkt_bench.cpp)
  target_include_directories(stride_bench_kkt PRIVATE ${STRIDE_MUMPS_SEQ_MPI_INCLUDE_DIR})
  target_link_libraries(stride_bench_kkt PRIVATE stride::backends stride::linalg
                        ${STRIDE_DMUMPS_SEQ_LIBRARY} benchmark::benchmark)
else()
  message(STATUS "stride_bench_kkt: MUMPS (libmumps-seq-dev) not found; not built")
endif()
