# A user's own project, built against an installed stride: proves find_package(stride) works.
cmake_minimum_required(VERSION 3.22)
project(stride_consumer LANGUAGES CXX)
find_package(stride 0.1 REQUIRED CONFIG)
add_executable(stride_consumer main.cpp)
target_link_libraries(stride_consumer PRIVATE stride::strategies stride::study stride::compare)
