include(GoogleTest)

function(stride_add_test name)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_link_libraries(${name} PRIVATE stride::ad GTest::gtest_main stride_warnings)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

stride_add_test(stride_ad_tests
  ad/batch_test.cpp
  ad/drivers_test.cpp
  ad/ops_test.cpp
  ad/recorder_test.cpp
  ad/sparsity_test.cpp
)

# Replaces operator new to count allocations: kept out of the sanitizer build, whose runtime owns
# operator new.
if(NOT STRIDE_SANITIZE)
  stride_add_test(stride_ad_alloc_tests ad/allocation_test.cpp)
endif()

stride_add_test(stride_linalg_tests linalg/sparse_ldlt_test.cpp linalg/front_factor_test.cpp)
target_link_libraries(stride_linalg_tests PRIVATE stride::linalg Eigen3::Eigen)
# The front kernel's test reaches its private header.
target_include_directories(stride_linalg_tests PRIVATE ${PROJECT_SOURCE_DIR}/linalg/src)

stride_add_test(stride_problem_tests
  problem/config_test.cpp
  problem/key_table_test.cpp
  problem/near_miss_test.cpp
  problem/enum_words_test.cpp
  problem/contact_test.cpp
  problem/multibody_test.cpp
  problem/tree_dynamics_test.cpp
  problem/periodic_test.cpp
  problem/transcription_test.cpp
  problem/least_squares_test.cpp
  problem/final_cost_test.cpp
  problem/generalized_force_test.cpp
)
target_link_libraries(stride_problem_tests PRIVATE stride::problem Eigen3::Eigen)

stride_add_test(stride_backends_tests backends/ipopt_test.cpp backends/backend_suite_test.cpp
  backends/stride_linear_solver_test.cpp backends/analysis_cache_test.cpp
  backends/al_schedule_test.cpp backends/kkt_check_test.cpp)
target_link_libraries(stride_backends_tests PRIVATE stride::backends stride::linalg Eigen3::Eigen)
# The analysis cache's test reaches its private header.
target_include_directories(stride_backends_tests PRIVATE ${PROJECT_SOURCE_DIR}/backends/src)

stride_add_test(stride_config_tests config/run_config_test.cpp config/config_reference_test.cpp
  config/mjcf_test.cpp)
target_link_libraries(stride_config_tests PRIVATE stride::config)
target_compile_definitions(stride_config_tests PRIVATE STRIDE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

stride_add_test(stride_compare_tests compare/run_test.cpp compare/suite_test.cpp
  compare/performance_profile_test.cpp)
target_link_libraries(stride_compare_tests PRIVATE stride::compare)
target_compile_definitions(stride_compare_tests PRIVATE STRIDE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

stride_add_test(stride_io_tests io/summary_test.cpp io/mpc_run_test.cpp io/stick_figure_test.cpp)
target_link_libraries(stride_io_tests PRIVATE stride::io)
target_compile_definitions(stride_io_tests PRIVATE STRIDE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

stride_add_test(stride_study_tests study/runner_test.cpp study/cell_result_test.cpp)
target_link_libraries(stride_study_tests PRIVATE stride::study)

stride_add_test(stride_apps_tests apps/solve_command_test.cpp
  apps/study_test.cpp apps/compare_test.cpp apps/output_dir_test.cpp apps/warm_start_test.cpp
  apps/option_file_test.cpp apps/fd_check_test.cpp apps/bad_input_test.cpp
  apps/exit_codes_test.cpp apps/examples_test.cpp apps/input_files_test.cpp
  apps/study_report_test.cpp apps/study_ensemble_test.cpp)
target_link_libraries(stride_apps_tests PRIVATE stride_app)
target_compile_definitions(stride_apps_tests PRIVATE STRIDE_EXE="$<TARGET_FILE:stride>"
                                                     STRIDE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(stride_apps_tests stride)

stride_add_test(stride_strategies_tests strategies/continuation_test.cpp
  strategies/predictor_test.cpp strategies/transfer_test.cpp strategies/grid_transfer_test.cpp
  strategies/race_test.cpp strategies/registry_test.cpp)
target_link_libraries(stride_strategies_tests PRIVATE stride::strategies)

stride_add_test(stride_mpc_tests mpc/plant_test.cpp mpc/controller_test.cpp
                mpc/task_criterion_test.cpp mpc/step_levers_test.cpp
                mpc/disturbance_observer_test.cpp mpc/reference_replan_test.cpp)
target_link_libraries(stride_mpc_tests PRIVATE stride::mpc)

# The house's shape: no include up the one-way order (docs/design.md), no function over 80 lines
# but the tables of keys and options.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME House.NoIncludeUpTheOrder COMMAND Python3::Interpreter
         ${PROJECT_SOURCE_DIR}/bench/house.py)
add_test(NAME House.NoFunctionOver80LinesButTables COMMAND Python3::Interpreter
         ${PROJECT_SOURCE_DIR}/bench/function_lengths.py --tables
         make_mpc_keys,ceres_table,slsqp_table)
