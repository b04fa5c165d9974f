# SPDX-License-Identifier: MIT
# The gdb pretty-printer (tools/gdb/hamilton_printers.py): gdb runs gdb_program in batch mode with
# the printer sourced, and check_gdb.cmake matches what it prints (label gdb). Without gdb the test
# is not added, unless HAMILTON_REQUIRE_GDB is ON (.ci/run sets it in the environment): then a test reports gdb missing.
# Defaults to the environment variable of the same name, so CI can require it under any preset.
if(DEFINED ENV{HAMILTON_REQUIRE_GDB})
  set(_require_gdb_default $ENV{HAMILTON_REQUIRE_GDB})
else()
  set(_require_gdb_default OFF)
endif()
option(HAMILTON_REQUIRE_GDB "Fail the test suite when gdb is not found" ${_require_gdb_default})
find_program(HAMILTON_GDB gdb)

add_executable(gdb_program gdb_program.cpp)
target_link_libraries(gdb_program PRIVATE hamilton::hamilton hamilton_project_options)
# Locals must exist in the debugger: no optimization, full debug information.
target_compile_options(gdb_program PRIVATE -O0 -g)

if(CMAKE_CROSSCOMPILING)
  message(STATUS "hamilton: cross build; the gdb pretty-printer test runs in the native presets")
elseif(HAMILTON_GDB)
  add_test(NAME gdb_printers
           COMMAND ${CMAKE_COMMAND} -DGDB=${HAMILTON_GDB} -DPROGRAM=$<TARGET_FILE:gdb_program>
                   -DPRINTERS=${PROJECT_SOURCE_DIR}/tools/gdb/hamilton_printers.py
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_gdb.cmake)
  set_tests_properties(gdb_printers PROPERTIES LABELS gdb TIMEOUT 120)
elseif(HAMILTON_REQUIRE_GDB)
  add_test(NAME gdb_printers COMMAND ${CMAKE_COMMAND} -E echo "HAMILTON_REQUIRE_GDB is set but gdb was not found")
  set_tests_properties(gdb_printers PROPERTIES LABELS gdb WILL_FAIL TRUE)
else()
  message(STATUS "hamilton: gdb not found; the gdb pretty-printer test is skipped")
endif()
