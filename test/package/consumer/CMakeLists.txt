# A separate CMake project that uses an installed obscal through find_package.
cmake_minimum_required(VERSION 3.16)
project(obscal_consumer LANGUAGES CXX)
find_package(obscal REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE obscal::calib)
