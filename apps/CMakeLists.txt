find_package(CLI11 REQUIRED CONFIG)
find_package(nlohmann_json 3.2 REQUIRED CONFIG)
find_package(yaml-cpp REQUIRED CONFIG)

# The plotting script travels inside the binary.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/plot_solution.py PLOT_SCRIPT)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/plot_study.py STUDY_PLOT_SCRIPT)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/plot_compare.py COMPARE_PLOT_SCRIPT)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/plot_mpc.py MPC_PLOT_SCRIPT)
configure_file(plot_script.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/plot_script.hpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS plot_solution.py plot_study.py
                                                  plot_compare.py plot_mpc.py)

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
  compare_report.cpp
  compare_run.cpp
  compare_starts.cpp
  compare_suite.cpp
  config_reference.cpp
  config_yaml.cpp
  exit_codes.cpp
  interrupt.cpp
  key_yaml.cpp
  mpc_command.cpp
  output_dir.cpp
  performance_profile.cpp
  plot_runner.cpp
  run_config.cpp
  run_keys.cpp
  solve_command.cpp
  solve_progress.cpp
  solve_summary.cpp
  study.cpp
  study_grid.cpp
  study_ensemble.cpp
  study_report.cpp
  study_results.cpp
  study_runner.cpp
  trajectory_io.cpp
)
target_include_directories(stride_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(stride_app PUBLIC stride::strategies stride::mpc CLI11::CLI11 nlohmann_json::nlohmann_json
                      yaml-cpp PRIVATE stride_warnings)
target_compile_definitions(stride_app PUBLIC STRIDE_VERSION="${PROJECT_VERSION}")

add_executable(stride stride_main.cpp)
target_link_libraries(stride PRIVATE stride_app stride_warnings)
install(TARGETS stride RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
