add_library(stride_strategies
  src/continuation.cpp
)
add_library(stride::strategies ALIAS stride_strategies)
set_target_properties(stride_strategies PROPERTIES EXPORT_NAME strategies
                      OUTPUT_NAME stride_strategies)
target_include_directories(stride_strategies PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(stride_strategies PUBLIC stride::backends
                      PRIVATE $<BUILD_INTERFACE:stride_warnings>)
install(TARGETS stride_strategies EXPORT strideTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
