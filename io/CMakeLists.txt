# What a run writes: output directories, trajectories, the solve summary, the plots.
find_package(nlohmann_json 3.2 REQUIRED CONFIG)

# The plotting scripts travel inside the library: an installed stride needs no data files.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/src/plot_solution.py PLOT_SCRIPT)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/src/plot_study.py STUDY_PLOT_SCRIPT)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/src/plot_compare.py COMPARE_PLOT_SCRIPT)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/src/plot_mpc.py MPC_PLOT_SCRIPT)
configure_file(src/plot_script.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/plot_script.hpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS src/plot_solution.py
             src/plot_study.py src/plot_compare.py src/plot_mpc.py)

stride_library(io
  src/interrupt.cpp
  src/mpc_files.cpp
  src/mpc_run.cpp
  src/output_dir.cpp
  src/plot_runner.cpp
  src/solve_run.cpp
  src/solve_summary.cpp
  src/summary_json.cpp
  src/trajectory_io.cpp
)
target_include_directories(stride_io PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(stride_io PUBLIC stride::config nlohmann_json::nlohmann_json)
target_compile_definitions(stride_io PRIVATE STRIDE_VERSION="${PROJECT_VERSION}")
