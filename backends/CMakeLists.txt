add_library(stride_backends
  src/ipopt/ipopt_solver.cpp
  src/solver.cpp
)
add_library(stride::backends ALIAS stride_backends)
set_target_properties(stride_backends PROPERTIES EXPORT_NAME backends OUTPUT_NAME stride_backends)
target_include_directories(stride_backends PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# Solver libraries stay private: only backends/src/<solver>/ includes their headers.
target_link_libraries(stride_backends PUBLIC stride::problem
                      PRIVATE PkgConfig::IPOPT $<BUILD_INTERFACE:stride_warnings>)
install(TARGETS stride_backends EXPORT strideTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
