add_library(stride_ad
  src/batch.cpp
  src/coloring.cpp
  src/derivative_tapes.cpp
  src/derivatives.cpp
  src/op.cpp
  src/recorder.cpp
  src/sparsity.cpp
  src/tape.cpp
)
add_library(stride::ad ALIAS stride_ad)
set_target_properties(stride_ad PROPERTIES EXPORT_NAME ad OUTPUT_NAME stride_ad)
target_include_directories(stride_ad PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(stride_ad PUBLIC cxx_std_20)
target_link_libraries(stride_ad PRIVATE TBB::tbb $<BUILD_INTERFACE:stride_warnings>
                      PUBLIC $<BUILD_INTERFACE:stride_options>)
install(TARGETS stride_ad EXPORT strideTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
