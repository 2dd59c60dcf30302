stride_library(backends
  src/backend_support.cpp
  src/ceres/ceres_solver.cpp
  src/ipopt/ipopt_solver.cpp
  src/nlopt/slsqp_solver.cpp
  src/solver.cpp
)
# Solver libraries stay private: only backends/src/<solver>/ includes their headers.
target_link_libraries(stride_backends PUBLIC stride::problem PRIVATE PkgConfig::IPOPT Ceres::ceres
                                                                      NLopt::nlopt)
