stride_library(strategies
  src/auto_strategy.cpp
  src/chain.cpp
  src/continuation.cpp
  src/grid_transfer.cpp
  src/race.cpp
  src/registry.cpp
  src/strategy_keys.cpp
)
find_package(Threads REQUIRED)
target_link_libraries(stride_strategies PUBLIC stride::backends PRIVATE Threads::Threads)
