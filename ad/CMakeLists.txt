stride_library(ad
  src/batch.cpp
  src/coloring.cpp
  src/derivative_tapes.cpp
  src/derivatives.cpp
  src/op.cpp
  src/recorder.cpp
  src/sparsity.cpp
  src/tape.cpp
)
target_link_libraries(stride_ad PRIVATE TBB::tbb PUBLIC $<BUILD_INTERFACE:stride_options>)
