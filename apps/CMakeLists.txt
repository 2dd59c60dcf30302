add_executable(stride stride_main.cpp)
