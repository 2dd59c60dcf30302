add_library(stride_problem
  src/collocation_nlp.cpp
  src/config.cpp
  src/multibody.cpp
  src/transcription.cpp
)
add_library(stride::problem ALIAS stride_problem)
set_target_properties(stride_problem PROPERTIES EXPORT_NAME problem OUTPUT_NAME stride_problem)
target_include_directories(stride_problem PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(stride_problem PUBLIC stride::ad PRIVATE $<BUILD_INTERFACE:stride_warnings>)
install(TARGETS stride_problem EXPORT strideTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
