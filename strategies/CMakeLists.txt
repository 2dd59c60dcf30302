stride_library(strategies
  src/continuation.cpp
  src/grid_transfer.cpp
)
target_link_libraries(stride_strategies PUBLIC stride::backends)
