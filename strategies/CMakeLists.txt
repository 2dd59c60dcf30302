stride_library(strategies
  src/continuation.cpp
)
target_link_libraries(stride_strategies PUBLIC stride::backends)
