# SPDX-License-Identifier: MIT
find_package(Catch2 2 REQUIRED)
find_package(glm REQUIRED)
include(Catch)
if(HAMILTON_HOST_TEST_HEADERS)
  # Cross builds (cmake/mingw-w64-x86_64.cmake): the host's header-only Catch2 and GLM, seen through
  # a directory that holds only them, so the target's compiler sees no other host header.
  set(_dir ${CMAKE_CURRENT_BINARY_DIR}/host-test-headers)
  file(MAKE_DIRECTORY ${_dir})
  foreach(_pkg catch2 glm)
    if(NOT EXISTS ${_dir}/${_pkg})
      file(CREATE_LINK ${HAMILTON_HOST_TEST_HEADERS}/${_pkg} ${_dir}/${_pkg} SYMBOLIC)
    endif()
  endforeach()
  set_target_properties(Catch2::Catch2 glm::glm PROPERTIES INTERFACE_INCLUDE_DIRECTORIES ${_dir})
endif()

# One Catch2 main, built with the same flags as the tests (so -fno-exceptions builds agree).
add_library(hamilton_test_support STATIC support/catch_main.cpp)
target_include_directories(hamilton_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hamilton_test_support PUBLIC hamilton::hamilton Catch2::Catch2 glm::glm
                      hamilton_project_options)

# Every tests/test_*.cpp is its own executable; ctest lists each Catch2 case and runs it by name.
# --warn NoTests: a name that selects no case fails instead of passing with nothing run. A ';' in a
# case name splits it into two such names (CMake lists), and under wine a non-ASCII character does
# not survive the command line, so case names are ASCII without ';'.
file(GLOB _hamilton_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(_src IN LISTS _hamilton_tests)
  get_filename_component(_name ${_src} NAME_WE)
  add_executable(${_name} ${_src})
  target_link_libraries(${_name} PRIVATE hamilton_test_support)
  catch_discover_tests(${_name} DISCOVERY_MODE PRE_TEST EXTRA_ARGS --warn NoTests)
endforeach()

# The batch tests again with HAMILTON_NO_GNU_VECTORS: the plain loops that compilers without GNU
# vectors (MSVC) run, checked bit for bit against the single-element functions on this compiler too.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  foreach(_name test_batch test_batch_anim)
    add_executable(${_name}_plain ${_name}.cpp)
    target_compile_definitions(${_name}_plain PRIVATE HAMILTON_NO_GNU_VECTORS)
    target_link_libraries(${_name}_plain PRIVATE hamilton_test_support)
    catch_discover_tests(${_name}_plain DISCOVERY_MODE PRE_TEST TEST_SUFFIX " [no GNU vectors]" EXTRA_ARGS --warn NoTests)
  endforeach()
endif()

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
set(_consumer_run consumer)
set(_find_opts -DCMAKE_PREFIX_PATH=${_prefix})
if(CMAKE_CROSSCOMPILING)
  # The toolchain re-roots package searches into the target's sysroot; name the package directly.
  list(APPEND _find_opts -Dhamilton_DIR=${_prefix}/${CMAKE_INSTALL_DATADIR}/cmake/hamilton)
  # The consumers are cross-built with the same toolchain and run through the same emulator.
  list(APPEND _consumer_opts -DCMAKE_TOOLCHAIN_FILE=${CMAKE_TOOLCHAIN_FILE})
  if(CMAKE_CROSSCOMPILING_EMULATOR)
    set(_consumer_run ${CMAKE_CROSSCOMPILING_EMULATOR} consumer${CMAKE_EXECUTABLE_SUFFIX})
  endif()
endif()
add_test(NAME package_find_package
         COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test ${PROJECT_SOURCE_DIR}/examples/consumer
                 ${CMAKE_CURRENT_BINARY_DIR}/consumer-find-package --build-generator ${CMAKE_GENERATOR}
                 --build-options ${_consumer_opts} ${_find_opts}
                 --test-command ${_consumer_run})
set_tests_properties(package_find_package PROPERTIES FIXTURES_REQUIRED hamilton_installed LABELS package)
foreach(_mode add_subdirectory fetchcontent)
  add_test(NAME package_${_mode}
           COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test ${CMAKE_CURRENT_SOURCE_DIR}/consumers/${_mode}
                   ${CMAKE_CURRENT_BINARY_DIR}/consumer-${_mode} --build-generator ${CMAKE_GENERATOR}
                   --build-options ${_consumer_opts} -DHAMILTON_SOURCE_DIR=${PROJECT_SOURCE_DIR}
                   --test-command ${_consumer_run})
  set_tests_properties(package_${_mode} PROPERTIES LABELS package)
endforeach()

add_subdirectory(accuracy)
add_subdirectory(fuzz)
add_subdirectory(gdb)

# pkg-config and the .deb, when the tools exist (Debian: pkg-config, dpkg). These, the single header
# and the docs and gdb checks drive the host's own tools and run what they build directly, so a cross
# build (test-mingw, where only the emulator can run a program) leaves them to the native presets.
find_program(HAMILTON_PKG_CONFIG NAMES pkg-config pkgconf)
find_program(HAMILTON_DPKG_DEB dpkg-deb)
set(_package_env -DCXX=${CMAKE_CXX_COMPILER} -DCXXFLAGS=${CMAKE_CXX_FLAGS} -DSOURCE_DIR=${PROJECT_SOURCE_DIR})
# The standard the script-driven compiles (single header, docs snippets) use: the build's own.
if(CMAKE_CXX_STANDARD)
  set(_hamilton_script_std ${CMAKE_CXX_STANDARD})
else()
  set(_hamilton_script_std 17)
endif()
if(HAMILTON_PKG_CONFIG AND NOT CMAKE_CROSSCOMPILING)
  add_test(NAME package_pkg_config
           COMMAND ${CMAKE_COMMAND} -DPKG_CONFIG=${HAMILTON_PKG_CONFIG} -DPREFIX=${_prefix} ${_package_env}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/consumer-pkg-config
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/package/pkg_config.cmake)
  set_tests_properties(package_pkg_config PROPERTIES FIXTURES_REQUIRED hamilton_installed LABELS package)
endif()
if(HAMILTON_PKG_CONFIG AND HAMILTON_DPKG_DEB AND NOT CMAKE_CROSSCOMPILING)
  add_test(NAME package_deb
           COMMAND ${CMAKE_COMMAND} -DCPACK=${CMAKE_CPACK_COMMAND} -DDPKG_DEB=${HAMILTON_DPKG_DEB}
                   -DPKG_CONFIG=${HAMILTON_PKG_CONFIG} -DBUILD_DIR=${PROJECT_BINARY_DIR} ${_package_env}
                   -DGENERATOR=${CMAKE_GENERATOR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/deb
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/package/deb.cmake)
  set_tests_properties(package_deb PROPERTIES LABELS package TIMEOUT 300)
endif()

# The single-header amalgamation (tools/amalgamate.cmake): every example builds and runs against it.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang" AND NOT CMAKE_CROSSCOMPILING)
  add_test(NAME single_header_examples
           COMMAND ${CMAKE_COMMAND} ${_package_env} -DSTANDARD=${_hamilton_script_std}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/single-header -P ${CMAKE_CURRENT_SOURCE_DIR}/package/single_header.cmake)
  set_tests_properties(single_header_examples PROPERTIES LABELS package TIMEOUT 600)
endif()
add_subdirectory(docs)

# Builds that only have to compile, built as part of `all`; the CTest tests rebuild them, so a
# `ctest` run alone also reports them.
#  - windows_macros: every header after <windows.h>'s function-like min/max macros.
#  - consumer_warnings: every public function for float, double and long double under the warning
#    flags of a strict consumer, with -Werror.
#  - consumer_warnings_fast_math: the same TU and flags under -ffast-math (MSVC /fp:fast), where clang
#    18+ adds -Wnan-infinity-disabled for every use of numeric_limits' infinity() and quiet_NaN().
add_library(hamilton_windows_macros OBJECT build_checks/windows_macros.cpp)
target_link_libraries(hamilton_windows_macros PRIVATE hamilton::hamilton glm::glm hamilton_project_options)
foreach(_variant consumer_warnings consumer_warnings_fast_math)
  add_library(hamilton_${_variant} OBJECT build_checks/consumer_warnings.cpp)
  target_link_libraries(hamilton_${_variant} PRIVATE hamilton::hamilton glm::glm)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(hamilton_${_variant} PRIVATE
      -Werror -Wall -Wextra -Wpedantic -Wconversion -Wsign-conversion -Wdouble-promotion -Wfloat-equal
      -Wold-style-cast -Wundef -Wcast-align -Wshadow -Wnull-dereference)
  elseif(MSVC)
    target_compile_options(hamilton_${_variant} PRIVATE /W4 /WX)
  endif()
endforeach()
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(hamilton_consumer_warnings_fast_math PRIVATE -ffast-math)
elseif(MSVC)
  target_compile_options(hamilton_consumer_warnings_fast_math PRIVATE /fp:fast)
endif()
foreach(_check windows_macros consumer_warnings consumer_warnings_fast_math)
  add_test(NAME build_${_check}
           COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target hamilton_${_check})
  set_tests_properties(build_${_check} PROPERTIES LABELS package)
endforeach()
