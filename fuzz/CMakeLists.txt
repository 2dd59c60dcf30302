# Fuzzers for every input a user hands stride: the YAML configuration with --set overrides, the
# warm-start CSV, the study grid, the compare suite and an MJCF model. Each is built twice: as a libFuzzer
# target when the compiler is Clang and STRIDE_BUILD_FUZZERS is on (.ci/run runs them for a
# bounded time under ASan + UBSan), and always as `<name>_corpus`, which replays the committed
# seed corpus and every crash found (fuzz/corpus/<name>/) as a CTest test.

foreach(name run_config trajectory study_grid compare_suite mjcf)
  add_executable(${name}_corpus ${name}_fuzzer.cpp corpus_main.cpp)
  target_link_libraries(${name}_corpus PRIVATE stride_app stride_warnings)
  if(STRIDE_BUILD_TESTS)
    add_test(NAME Fuzz.${name}_corpus
             COMMAND ${name}_corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  endif()
  if(STRIDE_BUILD_FUZZERS)
    add_executable(${name}_fuzzer ${name}_fuzzer.cpp)
    target_link_libraries(${name}_fuzzer PRIVATE stride_app stride_warnings)
    target_compile_options(${name}_fuzzer PRIVATE -fsanitize=fuzzer)
    target_link_options(${name}_fuzzer PRIVATE -fsanitize=fuzzer)
  endif()
endforeach()
