# SPDX-License-Identifier: MIT
find_package(Catch2 2 REQUIRED)
find_package(glm REQUIRED)
include(Catch)

# One Catch2 main, built with the same flags as the tests (so -fno-exceptions builds agree).
add_library(hamilton_test_support STATIC support/catch_main.cpp)
target_include_directories(hamilton_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hamilton_test_support PUBLIC hamilton::hamilton Catch2::Catch2 glm::glm
                      hamilton_project_options)

# Every tests/test_*.cpp is its own executable; ctest lists each Catch2 case.
file(GLOB _hamilton_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(_src IN LISTS _hamilton_tests)
  get_filename_component(_name ${_src} NAME_WE)
  add_executable(${_name} ${_src})
  target_link_libraries(${_name} PRIVATE hamilton_test_support)
  catch_discover_tests(${_name} DISCOVERY_MODE PRE_TEST)
endforeach()

# Every header, public and detail/, compiles as the only include of a translation unit.
file(GLOB _hamilton_headers CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}/include
     ${PROJECT_SOURCE_DIR}/include/hamilton/*.hpp ${PROJECT_SOURCE_DIR}/include/hamilton/detail/*.hpp)
set(_selfcontained_sources)
foreach(_h IN LISTS _hamilton_headers)
  string(MAKE_C_IDENTIFIER ${_h} _id)
  set(_cpp ${CMAKE_CURRENT_BINARY_DIR}/selfcontained/${_id}.cpp)
  file(CONFIGURE OUTPUT ${_cpp} CONTENT "#include <${_h}>\n#include <${_h}> // include guard\n")
  list(APPEND _selfcontained_sources ${_cpp})
endforeach()
add_library(hamilton_selfcontained OBJECT ${_selfcontained_sources})
target_link_libraries(hamilton_selfcontained PRIVATE hamilton::hamilton glm::glm hamilton_project_options)
add_test(NAME headers_self_contained
         COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target hamilton_selfcontained)
set_tests_properties(headers_self_contained PROPERTIES LABELS package)

# Packaging is tested like code: install, then build consumers with find_package,
# add_subdirectory and FetchContent.
set(_prefix ${CMAKE_CURRENT_BINARY_DIR}/install-prefix)
add_test(NAME package_install
         COMMAND ${CMAKE_COMMAND} --install ${PROJECT_BINARY_DIR} --prefix ${_prefix})
set_tests_properties(package_install PROPERTIES FIXTURES_SETUP hamilton_installed LABELS package)
set(_consumer_opts -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER} -DCMAKE_BUILD_TYPE=Release)
add_test(NAME package_find_package
         COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test ${PROJECT_SOURCE_DIR}/examples/consumer
                 ${CMAKE_CURRENT_BINARY_DIR}/consumer-find-package --build-generator ${CMAKE_GENERATOR}
                 --build-options ${_consumer_opts} -DCMAKE_PREFIX_PATH=${_prefix}
                 --test-command consumer)
set_tests_properties(package_find_package PROPERTIES FIXTURES_REQUIRED hamilton_installed LABELS package)
foreach(_mode add_subdirectory fetchcontent)
  add_test(NAME package_${_mode}
           COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test ${CMAKE_CURRENT_SOURCE_DIR}/consumers/${_mode}
                   ${CMAKE_CURRENT_BINARY_DIR}/consumer-${_mode} --build-generator ${CMAKE_GENERATOR}
                   --build-options ${_consumer_opts} -DHAMILTON_SOURCE_DIR=${PROJECT_SOURCE_DIR}
                   --test-command consumer)
  set_tests_properties(package_${_mode} PROPERTIES LABELS package)
endforeach()

add_subdirectory(accuracy)
add_subdirectory(fuzz)
