# SuiteSparse's AMD gives the fill-reducing ordering (Debian: libsuitesparse-dev).
find_path(STRIDE_AMD_INCLUDE_DIR amd.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(STRIDE_AMD_LIBRARY amd REQUIRED)

stride_library(linalg
  src/assembly_tree.cpp
  src/front_factor.cpp
  src/sparse_ldlt.cpp
)
target_include_directories(stride_linalg PRIVATE ${STRIDE_AMD_INCLUDE_DIR})
target_link_libraries(stride_linalg PRIVATE ${STRIDE_AMD_LIBRARY}
                                    PUBLIC $<BUILD_INTERFACE:stride_options>)
