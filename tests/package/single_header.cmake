# SPDX-License-Identifier: MIT
# cmake -DSOURCE_DIR=... -DWORK=... -DCXX=... -DCXXFLAGS=... -DSTANDARD=17 -P single_header.cmake
# Generates the single-header amalgamation (tools/amalgamate.cmake) into WORK/single, then builds and
# runs every example against it with -I WORK/single only (never include/): each example's
# #include <hamilton/X.hpp> becomes "hamilton.hpp", or "hamilton_X.hpp" for an opt-in header.
# Also compiles every generated file twice in one translation unit (#pragma once).
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE ${WORK})
execute_process(COMMAND ${CMAKE_COMMAND} -DINCLUDE_DIR=${SOURCE_DIR}/include -DOUTPUT_DIR=${WORK}/single
                        -P ${SOURCE_DIR}/tools/amalgamate.cmake RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "tools/amalgamate.cmake failed")
endif()
separate_arguments(flags UNIX_COMMAND "${CXXFLAGS}")
list(APPEND flags -std=c++${STANDARD} -O2 -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Werror -I${WORK}/single)

function(compile_and_check source output)
  execute_process(COMMAND ${CXX} ${flags} ${source} -o ${output} RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${source} does not compile against the single header:\n${err}")
  endif()
endfunction()

# Every generated file, each twice, in one translation unit.
file(GLOB singles RELATIVE ${WORK}/single ${WORK}/single/*.hpp)
set(all "")
foreach(s IN LISTS singles)
  string(APPEND all "#include \"${s}\"\n#include \"${s}\"\n")
endforeach()
file(WRITE ${WORK}/all_singles.cpp "${all}int main() { return hamilton::version > 0 ? 0 : 1; }\n")
compile_and_check(${WORK}/all_singles.cpp ${WORK}/all_singles)

file(GLOB examples ${SOURCE_DIR}/examples/*.cpp)
foreach(src IN LISTS examples)
  get_filename_component(name ${src} NAME_WE)
  file(READ ${src} text)
  string(REGEX MATCHALL "#include <hamilton/[a-z0-9_]+\\.hpp>" includes "${text}")
  foreach(inc IN LISTS includes)
    string(REGEX REPLACE "#include <hamilton/([a-z0-9_]+)\\.hpp>" "\\1" stem "${inc}")
    if(EXISTS ${WORK}/single/hamilton_${stem}.hpp)
      string(REPLACE "${inc}" "#include \"hamilton_${stem}.hpp\"" text "${text}")
    else()
      string(REPLACE "${inc}" "#include \"hamilton.hpp\"" text "${text}")
    endif()
  endforeach()
  if(text MATCHES "#include <hamilton/")
    message(FATAL_ERROR "${name}: an include of hamilton/ was not rewritten")
  endif()
  file(WRITE ${WORK}/${name}.cpp "${text}")
  compile_and_check(${WORK}/${name}.cpp ${WORK}/${name})
  # Examples that write files write them here, in the test's work directory.
  execute_process(COMMAND ${WORK}/${name} WORKING_DIRECTORY ${WORK} RESULT_VARIABLE rc OUTPUT_QUIET)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "example ${name} built against the single header failed (${rc})")
  endif()
  message(STATUS "example ${name}: built against the single header and ran")
endforeach()
