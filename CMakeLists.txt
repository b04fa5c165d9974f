# SPDX-License-Identifier: MIT
# Consumers (add_subdirectory, FetchContent, find_package) need CMake 3.16; the presets use 3.25.
cmake_minimum_required(VERSION 3.16...3.28)

# The version is written once, in version.hpp.
file(STRINGS include/hamilton/version.hpp _hamilton_version_lines REGEX "#define HAMILTON_VERSION_(MAJOR|MINOR|PATCH) ")
foreach(_part MAJOR MINOR PATCH)
  string(REGEX REPLACE ".*#define HAMILTON_VERSION_${_part} ([0-9]+).*" "\\1" _hamilton_${_part} "${_hamilton_version_lines}")
endforeach()
project(hamilton VERSION ${_hamilton_MAJOR}.${_hamilton_MINOR}.${_hamilton_PATCH}
        DESCRIPTION "Header-only C++17 quaternions for game and graphics code" LANGUAGES CXX)

# PROJECT_IS_TOP_LEVEL exists from CMake 3.21 on.
if(CMAKE_VERSION VERSION_LESS 3.21)
  string(COMPARE EQUAL "${CMAKE_SOURCE_DIR}" "${PROJECT_SOURCE_DIR}" _hamilton_top_level)
else()
  set(_hamilton_top_level ${PROJECT_IS_TOP_LEVEL})
endif()

option(HAMILTON_BUILD_TESTS "Build hamilton's tests" ${_hamilton_top_level})
option(HAMILTON_BUILD_EXAMPLES "Build hamilton's examples" ${_hamilton_top_level})
option(HAMILTON_BUILD_BENCH "Build hamilton's benchmarks" ${_hamilton_top_level})
option(HAMILTON_INSTALL "Generate hamilton's install target" ${_hamilton_top_level})
option(HAMILTON_WERROR "Treat warnings as errors on hamilton's own targets" ${_hamilton_top_level})
option(HAMILTON_BUILD_DOCS "Build hamilton's API reference with Doxygen (target docs)" OFF)
option(HAMILTON_NO_EXCEPTIONS "Build hamilton's own targets with -fno-exceptions -fno-rtti" OFF)

include(GNUInstallDirs)
add_library(hamilton INTERFACE)
add_library(hamilton::hamilton ALIAS hamilton)
target_include_directories(hamilton INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(hamilton INTERFACE cxx_std_17)

if(HAMILTON_BUILD_TESTS OR HAMILTON_BUILD_EXAMPLES OR HAMILTON_BUILD_BENCH)
  # Flags for hamilton's own targets only; nothing is set for a parent project.
  add_library(hamilton_project_options INTERFACE)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(hamilton_project_options INTERFACE
      -Wall -Wextra -Wpedantic -Wconversion -Wshadow $<$<BOOL:${HAMILTON_WERROR}>:-Werror>)
    if(HAMILTON_NO_EXCEPTIONS)
      target_compile_options(hamilton_project_options INTERFACE -fno-exceptions -fno-rtti)
      target_compile_definitions(hamilton_project_options INTERFACE CATCH_CONFIG_DISABLE_EXCEPTIONS)
    endif()
  elseif(MSVC)
    target_compile_options(hamilton_project_options INTERFACE /W4 $<$<BOOL:${HAMILTON_WERROR}>:/WX>)
  endif()
endif()

if(HAMILTON_INSTALL)
  include(CMakePackageConfigHelpers)
  install(DIRECTORY include/hamilton DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(FILES LICENSE DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/hamilton)
  install(TARGETS hamilton EXPORT hamiltonTargets)
  # Header-only: the package files are architecture-independent and go under share/.
  set(_hamilton_cmake_dir ${CMAKE_INSTALL_DATADIR}/cmake/hamilton)
  install(EXPORT hamiltonTargets NAMESPACE hamilton:: DESTINATION ${_hamilton_cmake_dir})
  configure_package_config_file(cmake/hamiltonConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/hamiltonConfig.cmake INSTALL_DESTINATION ${_hamilton_cmake_dir})
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/hamiltonConfigVersion.cmake
    COMPATIBILITY SameMajorVersion ARCH_INDEPENDENT)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/hamiltonConfig.cmake
                ${CMAKE_CURRENT_BINARY_DIR}/hamiltonConfigVersion.cmake
          DESTINATION ${_hamilton_cmake_dir})
  # pkg-config: hamilton.pc, written at install time so its prefix is the one installed into
  # (cmake --install --prefix, or /usr in the .deb). Header-only: Cflags only, no Libs.
  install(CODE "set(HAMILTON_PC_PREFIX \"\${CMAKE_INSTALL_PREFIX}\")
    set(CMAKE_INSTALL_INCLUDEDIR \"${CMAKE_INSTALL_INCLUDEDIR}\")
    set(PROJECT_DESCRIPTION \"${PROJECT_DESCRIPTION}\")
    set(PROJECT_VERSION \"${PROJECT_VERSION}\")
    configure_file(\"${CMAKE_CURRENT_SOURCE_DIR}/cmake/hamilton.pc.in\"
                   \"${CMAKE_CURRENT_BINARY_DIR}/pkgconfig/hamilton.pc\" @ONLY)")
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/pkgconfig/hamilton.pc DESTINATION ${CMAKE_INSTALL_DATADIR}/pkgconfig)
  # The gdb pretty-printer (source it from .gdbinit; docs/integration.md) and the licence, where
  # Debian keeps it (share/doc/<package>/copyright).
  install(FILES tools/gdb/hamilton_printers.py DESTINATION ${CMAKE_INSTALL_DATADIR}/hamilton/gdb)
  install(FILES LICENSE DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/hamilton RENAME copyright)

  # A .deb (cpack -G DEB): architecture-independent, no dependencies.
  set(HAMILTON_PACKAGE_MAINTAINER "hamilton maintainers" CACHE STRING "Maintainer field of the .deb")
  set(CPACK_PACKAGE_NAME hamilton)
  set(CPACK_PACKAGE_VENDOR "hamilton")
  set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
  set(CPACK_PACKAGE_DESCRIPTION "hamilton is a header-only C++17 quaternion library: the headers, \
the CMake package, hamilton.pc for pkg-config and a gdb pretty-printer.")
  set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
  set(CPACK_PACKAGE_CONTACT "${HAMILTON_PACKAGE_MAINTAINER}")
  set(CPACK_RESOURCE_FILE_LICENSE ${CMAKE_CURRENT_SOURCE_DIR}/LICENSE)
  set(CPACK_GENERATOR DEB)
  set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
  set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
  set(CPACK_DEBIAN_PACKAGE_ARCHITECTURE all)
  set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${HAMILTON_PACKAGE_MAINTAINER}")
  set(CPACK_DEBIAN_PACKAGE_SECTION libdevel)
  set(CPACK_DEBIAN_PACKAGE_DEPENDS "")
  set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS OFF)
  include(CPack)
endif()

# The single-header amalgamation, into <build>/single_include (tools/amalgamate.cmake).
if(_hamilton_top_level)
  add_custom_target(single_header
    COMMAND ${CMAKE_COMMAND} -DINCLUDE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/include
            -DOUTPUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/single_include -P ${CMAKE_CURRENT_SOURCE_DIR}/tools/amalgamate.cmake
    VERBATIM COMMENT "single header: ${CMAKE_CURRENT_BINARY_DIR}/single_include/hamilton.hpp")
endif()

# The tests, examples and benchmarks use newer CMake (file(CONFIGURE) is 3.18; the presets need 3.25).
if((HAMILTON_BUILD_TESTS OR HAMILTON_BUILD_EXAMPLES OR HAMILTON_BUILD_BENCH) AND CMAKE_VERSION VERSION_LESS 3.20)
  message(FATAL_ERROR "hamilton's tests, examples and benchmarks need CMake 3.20; consumers need 3.16 "
                      "(set HAMILTON_BUILD_TESTS, HAMILTON_BUILD_EXAMPLES and HAMILTON_BUILD_BENCH to OFF)")
endif()
if(HAMILTON_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(HAMILTON_BUILD_DOCS OR HAMILTON_BUILD_TESTS)
  add_subdirectory(docs)
endif()
if(HAMILTON_BUILD_EXAMPLES)
  enable_testing()
  add_subdirectory(examples)
endif()
if(HAMILTON_BUILD_BENCH)
  enable_testing()
  add_subdirectory(bench)
endif()
