stride_library(backends
  src/ipopt/ipopt_solver.cpp
  src/solver.cpp
)
# Solver libraries stay private: only backends/src/<solver>/ includes their headers.
target_link_libraries(stride_backends PUBLIC stride::problem PRIVATE PkgConfig::IPOPT)
