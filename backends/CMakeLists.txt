stride_library(backends
  src/al_schedule.cpp
  src/analysis_cache.cpp
  src/backend_support.cpp
  src/gradient_scaling.cpp
  src/kkt_check.cpp
  src/ceres/ceres_solver.cpp
  src/ipopt/ipopt_solver.cpp
  src/ipopt/option_file.cpp
  src/ipopt/stride_linear_solver.cpp
  src/nlopt/slsqp_solver.cpp
  src/solver.cpp
)
# Which BLAS serves MUMPS decides Ipopt's path (round-off), and Debian's Ceres brings ATLAS's
# onto the link line: OpenBLAS (serial, so deterministic) goes first, --no-as-needed because
# nothing of ours calls BLAS directly (docs/experiments.md: MUMPS, BLAS and options).
find_library(STRIDE_OPENBLAS_LIBRARY NAMES openblas libopenblas.so.0)
if(STRIDE_OPENBLAS_LIBRARY)
  set(STRIDE_BLAS_FIRST "-Wl,--push-state,--no-as-needed" ${STRIDE_OPENBLAS_LIBRARY}
                        "-Wl,--pop-state")
else()
  message(WARNING "OpenBLAS not found (libopenblas0-serial): MUMPS may use ATLAS, whose "
                  "round-off takes Ipopt down another path")
endif()
# Solver libraries stay private: only backends/src/<solver>/ includes their headers.
target_link_libraries(stride_backends PUBLIC stride::problem
                                      PRIVATE stride::linalg PkgConfig::IPOPT ${STRIDE_BLAS_FIRST} Ceres::ceres
                                              NLopt::nlopt)
