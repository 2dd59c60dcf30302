find_package(CLI11 REQUIRED CONFIG)
find_package(nlohmann_json 3.2 REQUIRED CONFIG)
find_package(yaml-cpp REQUIRED CONFIG)

add_library(stride_app STATIC
  ad_demo.cpp
  check_derivatives_command.cpp
  cli_ad_demo.cpp
  cli_compare.cpp
  cli_config_reference.cpp
  cli_mpc.cpp
  cli_solve.cpp
  cli_study.cpp
  command_line.cpp
  compare.cpp
  exit_codes.cpp
  mpc_command.cpp
  solve_command.cpp
  solve_progress.cpp
  study.cpp
)
target_include_directories(stride_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(stride_app PUBLIC stride::study stride::compare CLI11::CLI11
                      nlohmann_json::nlohmann_json yaml-cpp PRIVATE stride_warnings)
target_compile_definitions(stride_app PUBLIC STRIDE_VERSION="${PROJECT_VERSION}")

add_executable(stride stride_main.cpp)
target_link_libraries(stride PRIVATE stride_app stride_warnings)
install(TARGETS stride RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
