cmake_minimum_required(VERSION 3.22)
project(stride VERSION 0.1.0 DESCRIPTION "Trajectory optimisation through contact" LANGUAGES CXX)

option(STRIDE_BUILD_TESTS "Build the GoogleTest suites" ON)
option(STRIDE_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(STRIDE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(STRIDE_BUILD_FUZZERS "Build the libFuzzer targets (needs Clang; see fuzz/)" OFF)
option(STRIDE_BUILD_PYTHON "Build the Python module (import stride; pybind11 and numpy)" ON)
option(STRIDE_NATIVE "Tune for this machine's CPU (-march=native); off for portable binaries" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# --- Dependencies: all Debian packages (see scripts/install-deps.sh) -------------------------
find_package(Eigen3 3.3 REQUIRED CONFIG)
find_package(TBB REQUIRED CONFIG)
find_package(Ceres REQUIRED CONFIG)
find_package(NLopt REQUIRED CONFIG)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt>=3.11)
if(STRIDE_BUILD_TESTS)
  find_package(GTest REQUIRED CONFIG)
endif()
if(STRIDE_BUILD_BENCH)
  find_package(benchmark REQUIRED CONFIG)
  pkg_check_modules(ADOLC IMPORTED_TARGET adolc)  # optional: the AD competitor in bench/
endif()

# --- Flags for our own targets only -----------------------------------------------------------
add_library(stride_warnings INTERFACE)
target_compile_options(stride_warnings INTERFACE -Wall -Wextra -Werror
  # GCC 12 reports false -Wrestrict positives inside std::string concatenation (GCC PR 105329).
  $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-restrict>)
add_library(stride_options INTERFACE)
# Lanes of the batch interpreter must round exactly like the scalar path: no FMA contraction.
target_compile_options(stride_options INTERFACE -ffp-contract=off
                       $<$<BOOL:${STRIDE_NATIVE}>:-march=native>)
if(STRIDE_SANITIZE)
  target_compile_options(stride_options INTERFACE -fsanitize=address,undefined
                         -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(stride_options INTERFACE -fsanitize=address,undefined)
endif()
if(STRIDE_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "STRIDE_BUILD_FUZZERS needs Clang (-DCMAKE_CXX_COMPILER=clang++)")
  endif()
endif()

# One library target per top-level folder: stride_<name>, alias stride::<name>, public headers
# under <folder>/include/stride/<folder>/, installed and exported.
function(stride_library name)
  add_library(stride_${name} ${ARGN})
  add_library(stride::${name} ALIAS stride_${name})
  set_target_properties(stride_${name} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME stride_${name})
  target_include_directories(stride_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_features(stride_${name} PUBLIC cxx_std_20)
  target_link_libraries(stride_${name} PRIVATE $<BUILD_INTERFACE:stride_warnings>)
  install(TARGETS stride_${name} EXPORT strideTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()

add_subdirectory(ad)
add_subdirectory(linalg)
add_subdirectory(problem)
add_subdirectory(backends)
add_subdirectory(strategies)
add_subdirectory(mpc)
add_subdirectory(config)
add_subdirectory(io)
add_subdirectory(study)
add_subdirectory(compare)
add_subdirectory(apps)

if(STRIDE_BUILD_FUZZERS)
  # Coverage for libFuzzer in the libraries that read what the fuzzers feed (configurations,
  # key tables, CSV, grids, suites, MJCF); not in the numerical ones (ad, linalg, backends,
  # strategies, mpc), where it would slow the sanitized tests built in the same tree 2-3x and
  # tell the fuzzers nothing about parsing. The fuzzer targets link the driver themselves.
  foreach(lib stride_problem stride_config stride_io stride_study stride_compare stride_app)
    target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link)
  endforeach()
endif()

if(STRIDE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(STRIDE_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(STRIDE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
add_subdirectory(fuzz)

# --- Installation: find_package(stride) for users' own projects ------------------------------
install(EXPORT strideTargets NAMESPACE stride:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/stride)
configure_package_config_file(cmake/strideConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/strideConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/stride)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/strideConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/strideConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/strideConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/stride)
