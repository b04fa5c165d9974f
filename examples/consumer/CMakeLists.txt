# The two lines a user adds to their own CMakeLists.txt are marked below.
cmake_minimum_required(VERSION 3.16)
project(consumer LANGUAGES CXX)

find_package(hamilton CONFIG REQUIRED)                       # line 1
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE hamilton::hamilton)   # line 2
