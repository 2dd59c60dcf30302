find_package(CLI11 REQUIRED CONFIG)
find_package(nlohmann_json 3.2 REQUIRED CONFIG)

add_executable(stride
  stride_main.cpp
  ad_demo.cpp
  output_dir.cpp
)
target_include_directories(stride PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(stride PRIVATE stride::problem CLI11::CLI11 nlohmann_json::nlohmann_json
                      stride_warnings)
target_compile_definitions(stride PRIVATE STRIDE_VERSION="${PROJECT_VERSION}")
install(TARGETS stride RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
