# SPDX-License-Identifier: MIT
# The benchmark, built twice per compiler: with -O2 and no -march (as many games ship), and with
# -O3 -march=native. CTest runs each once in --quick mode (label bench, no timing asserted); the
# `run` target (the README's main job) runs them all in full, one after the other, prints the
# summaries, writes bench-<compiler>-<build>.csv and summary-<compiler>-<build>.txt and, when gnuplot
# is installed, draws bench.png with plot.sh. When the project's compiler is g++ and clang++ is
# installed, `run` also configures and builds the same benchmark with clang++ in a sub-build
# (bench/clang, the same flags) and runs it after the g++ builds, so one main job measures both.
find_package(Catch2 2 REQUIRED)
find_package(glm REQUIRED)
include(CheckCXXCompilerFlag)

option(HAMILTON_BENCH_NATIVE "Also build the benchmark with -O3 -march=native" ON)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set(_cc g++)
  find_program(HAMILTON_CLANGXX NAMES clang++ clang++-14)
  set(_clang_default OFF)
  if(HAMILTON_CLANGXX)
    set(_clang_default ON)
  endif()
  option(HAMILTON_BENCH_CLANG "Also build and run the benchmark with clang++ (a sub-build of the run target)"
         ${_clang_default})
elseif(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  set(_cc clang)
else()
  set(_cc ${CMAKE_CXX_COMPILER_ID})
endif()
check_cxx_compiler_flag(-march=native HAMILTON_HAS_MARCH_NATIVE)

if(NOT TARGET run)
  add_custom_target(run)
endif()

string(TOUPPER "${CMAKE_BUILD_TYPE}" _bt)
set(_base_flags "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_bt}}")

set(_bench_builds O2)
set(_bench_opts_O2 -O2)
if(HAMILTON_BENCH_NATIVE AND HAMILTON_HAS_MARCH_NATIVE)
  list(APPEND _bench_builds O3-native)
  set(_bench_opts_O3-native -O3 -march=native)
endif()

set(_csvs)
set(_runs)
foreach(_b IN LISTS _bench_builds)
  string(MAKE_C_IDENTIFIER ${_b} _id)
  set(_exe bench_rotate_${_id})
  add_executable(${_exe} bench_rotate.cpp)
  target_link_libraries(${_exe} PRIVATE hamilton::hamilton Catch2::Catch2 glm::glm hamilton_project_options)
  # Added after the build type's flags, so these win (-O2 or -O3 last on the command line).
  target_compile_options(${_exe} PRIVATE ${_bench_opts_${_b}})
  string(REPLACE ";" " " _extra "${_bench_opts_${_b}}")
  string(STRIP "${_base_flags} ${_extra}" _flags)
  set(_native 0)
  if(_b STREQUAL "O3-native")
    set(_native 1)
  endif()
  target_compile_definitions(${_exe} PRIVATE HAMILTON_BENCH_LABEL="${_cc}-${_b}" HAMILTON_BENCH_FLAGS="${_flags}"
                                             HAMILTON_BENCH_NATIVE=${_native})
  add_test(NAME bench_${_id}_quick COMMAND ${_exe} --quick)
  set_tests_properties(bench_${_id}_quick PROPERTIES LABELS bench)
  if(_b STREQUAL "O2" AND NOT CMAKE_CROSSCOMPILING)
    # report.sh on a quick run's files: a table with every operation row and the goal count; and on
    # the full run in results/ (a quick run has no 4 Mi cells), the table of the 4 Mi misses.
    set(_qdir ${CMAKE_CURRENT_BINARY_DIR}/quick-report)
    add_test(NAME bench_report
             COMMAND bash -c "mkdir -p '${_qdir}' && '$<TARGET_FILE:${_exe}>' --quick --csv '${_qdir}/bench-${_cc}-O2.csv' --summary '${_qdir}/summary-${_cc}-O2.txt' > /dev/null && bash '${CMAKE_CURRENT_SOURCE_DIR}/report.sh' '${_qdir}' > '${_qdir}/report.md' && grep -q '^| from_mat3 | [0-9*]' '${_qdir}/report.md' && grep -q '^| palette 3x4 xyz scale | [0-9*]' '${_qdir}/report.md' && grep -q '^Goals met: [0-9]*, missed: [0-9]*[.]$' '${_qdir}/report.md' && bash '${CMAKE_CURRENT_SOURCE_DIR}/report.sh' '${CMAKE_CURRENT_SOURCE_DIR}/results' | grep -q '^| batch normalize | [0-9][.][0-9]* / [0-9][.][0-9]* cp |'")
    set_tests_properties(bench_report PROPERTIES LABELS bench)
  endif()
  set(_csv ${CMAKE_CURRENT_BINARY_DIR}/bench-${_cc}-${_b}.csv)
  list(APPEND _csvs ${_csv})
  add_custom_target(run_bench_${_id}
    COMMAND ${_exe} --csv ${_csv} --summary ${CMAKE_CURRENT_BINARY_DIR}/summary-${_cc}-${_b}.txt
    DEPENDS ${_exe} USES_TERMINAL WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
    COMMENT "benchmark ${_cc} ${_b} (full run)")
  if(_runs)
    # One benchmark at a time: two running together would share the cores and the memory bus.
    list(GET _runs -1 _prev)
    add_dependencies(run_bench_${_id} ${_prev})
  endif()
  list(APPEND _runs run_bench_${_id})
endforeach()

if(HAMILTON_BENCH_CLANG)
  # The same project configured with clang++ and only its benchmark executables built; not part of
  # `all` (the test presets do not pay for it), only of `run`.
  include(ExternalProject)
  set(_clang_dir ${CMAKE_CURRENT_BINARY_DIR}/clang)
  set(_clang_targets)
  foreach(_b IN LISTS _bench_builds)
    string(MAKE_C_IDENTIFIER ${_b} _id)
    list(APPEND _clang_targets --target bench_rotate_${_id})
  endforeach()
  ExternalProject_Add(hamilton_bench_clang
    SOURCE_DIR ${PROJECT_SOURCE_DIR}
    BINARY_DIR ${_clang_dir}
    CMAKE_ARGS -DCMAKE_CXX_COMPILER=${HAMILTON_CLANGXX} -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE}
               "-DCMAKE_CXX_FLAGS=${CMAKE_CXX_FLAGS}" "-DCMAKE_CXX_FLAGS_${_bt}=${CMAKE_CXX_FLAGS_${_bt}}"
               -DCMAKE_CXX_EXTENSIONS=${CMAKE_CXX_EXTENSIONS} -DHAMILTON_BUILD_TESTS=OFF
               -DHAMILTON_BUILD_EXAMPLES=OFF -DHAMILTON_INSTALL=OFF -DHAMILTON_BENCH_NATIVE=${HAMILTON_BENCH_NATIVE}
    BUILD_COMMAND ${CMAKE_COMMAND} --build ${_clang_dir} ${_clang_targets}
    INSTALL_COMMAND ""
    BUILD_ALWAYS ON
    EXCLUDE_FROM_ALL ON
    USES_TERMINAL_CONFIGURE ON USES_TERMINAL_BUILD ON)
  foreach(_b IN LISTS _bench_builds)
    string(MAKE_C_IDENTIFIER ${_b} _id)
    set(_csv ${CMAKE_CURRENT_BINARY_DIR}/bench-clang-${_b}.csv)
    list(APPEND _csvs ${_csv})
    add_custom_target(run_bench_clang_${_id}
      COMMAND ${_clang_dir}/bench/bench_rotate_${_id} --csv ${_csv}
              --summary ${CMAKE_CURRENT_BINARY_DIR}/summary-clang-${_b}.txt
      DEPENDS hamilton_bench_clang USES_TERMINAL WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
      COMMENT "benchmark clang ${_b} (full run)")
    list(GET _runs -1 _prev)
    add_dependencies(run_bench_clang_${_id} ${_prev})
    list(APPEND _runs run_bench_clang_${_id})
  endforeach()
endif()

# No benchmark starts before every benchmark executable is built (a compile running next to a
# benchmark would share its cores).
list(GET _runs 0 _first_run)
foreach(_b IN LISTS _bench_builds)
  string(MAKE_C_IDENTIFIER ${_b} _id)
  add_dependencies(${_first_run} bench_rotate_${_id})
endforeach()
if(HAMILTON_BENCH_CLANG)
  add_dependencies(${_first_run} hamilton_bench_clang)
endif()

# The operations table of the whole run as Markdown, every build side by side (report.md).
add_custom_target(run_bench_report
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/report.sh ${CMAKE_CURRENT_BINARY_DIR} > ${CMAKE_CURRENT_BINARY_DIR}/report.md
  COMMAND ${CMAKE_COMMAND} -E echo "the table of the run, every build side by side: ${CMAKE_CURRENT_BINARY_DIR}/report.md"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} USES_TERMINAL)
add_dependencies(run_bench_report ${_runs})
add_dependencies(run run_bench_report)

find_program(HAMILTON_GNUPLOT gnuplot)
if(HAMILTON_GNUPLOT)
  add_custom_target(run_bench_plot
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plot.sh ${CMAKE_CURRENT_BINARY_DIR}/bench.png ${_csvs}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} USES_TERMINAL
    COMMENT "plot ns/point against N: ${CMAKE_CURRENT_BINARY_DIR}/bench.png")
  add_dependencies(run_bench_plot ${_runs})
  add_dependencies(run run_bench_plot)
else()
  message(STATUS "hamilton: gnuplot not found, the benchmark plot is skipped")
  add_dependencies(run ${_runs})
endif()
