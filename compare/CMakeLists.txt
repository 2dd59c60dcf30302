# The comparison: suites of problems x starts x solvers, run and reported.
stride_library(compare
  src/performance_profile.cpp
  src/report.cpp
  src/run.cpp
  src/starts.cpp
  src/suite.cpp
)
target_link_libraries(stride_compare PUBLIC stride::io)
