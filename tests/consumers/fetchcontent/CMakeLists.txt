cmake_minimum_required(VERSION 3.16)
project(consumer LANGUAGES CXX)
include(FetchContent)
# A user would give GIT_REPOSITORY and GIT_TAG; a local SOURCE_DIR keeps the test offline.
FetchContent_Declare(hamilton SOURCE_DIR ${HAMILTON_SOURCE_DIR})
FetchContent_MakeAvailable(hamilton)
add_executable(consumer ${HAMILTON_SOURCE_DIR}/examples/consumer/main.cpp)
target_link_libraries(consumer PRIVATE hamilton::hamilton)
