cmake_minimum_required(VERSION 3.16)
project(consumer LANGUAGES CXX)
add_subdirectory(${HAMILTON_SOURCE_DIR} hamilton)
add_executable(consumer ${HAMILTON_SOURCE_DIR}/examples/consumer/main.cpp)
target_link_libraries(consumer PRIVATE hamilton::hamilton)
# hamilton must not build its own tests or set global flags when it is not the top-level project.
if(TARGET hamilton_test_support OR HAMILTON_BUILD_TESTS OR CMAKE_CXX_STANDARD)
  message(FATAL_ERROR "hamilton leaked its project settings into the parent project")
endif()
