# The computational study: grids of cells, their solves, the report.
stride_library(study
  src/cell_result_json.cpp
  src/ensemble_report.cpp
  src/grid.cpp
  src/report.cpp
  src/results.cpp
  src/process_pool.cpp
  src/runner.cpp
  src/thread_pool.cpp
)
target_link_libraries(stride_study PUBLIC stride::io)
find_package(Threads REQUIRED)
target_link_libraries(stride_study PRIVATE Threads::Threads)
