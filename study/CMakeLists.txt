# The computational study: grids of cells, their solves, the report.
stride_library(study
  src/ensemble_report.cpp
  src/grid.cpp
  src/report.cpp
  src/results.cpp
  src/runner.cpp
)
target_link_libraries(stride_study PUBLIC stride::io)
