# SPDX-License-Identifier: MIT
# hamilton_pkg_config_consumer(): compiles and runs examples/consumer/main.cpp with the flags of
# `pkg-config --cflags hamilton` and nothing else, so only the .pc file can point at the headers.
# Variables: PKG_CONFIG, PC_DIR (where hamilton.pc is), SYSROOT (optional: PKG_CONFIG_SYSROOT_DIR),
# EXPECT_CFLAGS (the exact flags pkg-config must print), CXX, CXXFLAGS (the build's own, e.g.
# -stdlib=libc++), SOURCE_DIR, WORK.
function(hamilton_pkg_config_consumer)
  set(ENV{PKG_CONFIG_LIBDIR} "${PC_DIR}")  # only this directory: never a system hamilton.pc
  set(ENV{PKG_CONFIG_PATH} "")
  if(SYSROOT)
    set(ENV{PKG_CONFIG_SYSROOT_DIR} "${SYSROOT}")
  else()
    unset(ENV{PKG_CONFIG_SYSROOT_DIR})
  endif()
  execute_process(COMMAND ${PKG_CONFIG} --cflags hamilton OUTPUT_VARIABLE cflags RESULT_VARIABLE rc
                  OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "pkg-config --cflags hamilton failed (${rc}) with PKG_CONFIG_LIBDIR=${PC_DIR}")
  endif()
  message(STATUS "pkg-config --cflags hamilton: ${cflags}")
  if(NOT cflags STREQUAL EXPECT_CFLAGS)
    message(FATAL_ERROR "pkg-config --cflags hamilton gave '${cflags}', expected '${EXPECT_CFLAGS}'")
  endif()
  execute_process(COMMAND ${PKG_CONFIG} --libs hamilton OUTPUT_VARIABLE libs OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT libs STREQUAL "")
    message(FATAL_ERROR "header-only hamilton.pc has Libs: '${libs}'")
  endif()
  separate_arguments(cflags_list UNIX_COMMAND "${cflags}")
  separate_arguments(cxxflags_list UNIX_COMMAND "${CXXFLAGS}")
  file(MAKE_DIRECTORY ${WORK})
  execute_process(COMMAND ${CXX} ${cxxflags_list} -std=c++17 ${cflags_list} ${SOURCE_DIR}/examples/consumer/main.cpp
                          -o ${WORK}/pkg-config-consumer
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the pkg-config consumer did not compile:\n${err}")
  endif()
  execute_process(COMMAND ${WORK}/pkg-config-consumer RESULT_VARIABLE rc OUTPUT_VARIABLE out)
  message(STATUS "${out}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the pkg-config consumer failed (${rc})")
  endif()
endfunction()
