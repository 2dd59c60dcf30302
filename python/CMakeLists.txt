# `import stride`: the toolkit from Python, built with pybind11 and numpy (Debian's packages).
# The package is assembled in <build>/python/stride (its Python files copied, the compiled
# _core beside them), so PYTHONPATH=<build>/python imports it from the build tree; `cmake
# --install` puts it where Debian's Python finds it (STRIDE_PYTHON_INSTALL_DIR: lib/python3.X/
# dist-packages under the prefix, not CMAKE_INSTALL_LIBDIR, which is lib/<triplet> for /usr).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  # Debian's interpreter, whose numpy and scipy are Debian's packages, rather than whichever
  # python3 comes first on PATH (a pyenv's has neither).
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 REQUIRED CONFIG)
find_package(yaml-cpp REQUIRED CONFIG)
find_package(nlohmann_json 3.2 REQUIRED CONFIG)

pybind11_add_module(stride_python MODULE
  src/arrays.cpp
  src/config_binding.cpp
  src/engines_binding.cpp
  src/interruptible.cpp
  src/module.cpp
  src/nlp_binding.cpp
  src/python_values.cpp
  src/solve_binding.cpp
)
set_target_properties(stride_python PROPERTIES OUTPUT_NAME _core
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/stride)
target_compile_definitions(stride_python PRIVATE STRIDE_VERSION="${PROJECT_VERSION}")
target_link_libraries(stride_python PRIVATE stride::io stride::strategies stride::study
                      stride::compare yaml-cpp
                      nlohmann_json::nlohmann_json stride_warnings)

set(STRIDE_PYTHON_FILES __init__.py _errors.py _result.py _nlp.py mpc.py)
foreach(f ${STRIDE_PYTHON_FILES})
  configure_file(stride/${f} ${CMAKE_BINARY_DIR}/python/stride/${f} COPYONLY)
endforeach()

set(STRIDE_PYTHON_INSTALL_DIR
    "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE PATH "Where cmake --install puts the stride package (relative: under the prefix)")
install(TARGETS stride_python LIBRARY DESTINATION ${STRIDE_PYTHON_INSTALL_DIR}/stride)
foreach(f ${STRIDE_PYTHON_FILES})
  install(FILES stride/${f} DESTINATION ${STRIDE_PYTHON_INSTALL_DIR}/stride)
endforeach()

if(STRIDE_BUILD_TESTS)
  # One CTest test per pytest file, so that CTest runs them beside the C++ suites.
  file(GLOB STRIDE_PYTHON_TESTS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/python/test_*.py)
  foreach(t ${STRIDE_PYTHON_TESTS})
    get_filename_component(name ${t} NAME_WE)
    add_test(NAME Python.${name}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${t})
    set_tests_properties(Python.${name} PROPERTIES
                         ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;STRIDE_EXAMPLES=${PROJECT_SOURCE_DIR}/examples"
                         LABELS python)
  endforeach()
endif()
