# SPDX-License-Identifier: MIT
# Checked docs (label docs): the outputs pasted into README.md and docs/ are the programs' output,
# and the README's code blocks marked <!-- compile --> compile and run.
# The pasted outputs are those of the reference toolchain, g++ (docs/examples.md says so): another
# compiler may round a printed residue differently (clang++-19 prints euler_orders' "0 degrees
# apart" as 3.2e-15), so the comparison runs in the g++ builds only.
if(CMAKE_CROSSCOMPILING)
  message(STATUS "hamilton: cross build; the docs checks run in the native presets")
elseif(HAMILTON_BUILD_EXAMPLES AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  message(STATUS "hamilton: docs_example_outputs runs with g++ only (the outputs in docs/ are g++'s)")
elseif(HAMILTON_BUILD_EXAMPLES)
  file(GLOB _doc_examples CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/*.cpp)
  list(GET _doc_examples 0 _first)
  get_filename_component(_first ${_first} NAME_WE)
  # Fast math and FMA contraction (-march=native, -ffp-contract=fast) round residues differently:
  # there the outputs must match with their numbers masked.
  set(_numbers_may_differ OFF)
  if(CMAKE_CXX_FLAGS MATCHES "fast-math|Ofast|finite-math|march=native|ffp-contract=fast")
    set(_numbers_may_differ ON)
  endif()
  add_test(NAME docs_example_outputs
           COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DEXAMPLES_DIR=$<TARGET_FILE_DIR:${_first}>
                   -DNUMBERS_MAY_DIFFER=${_numbers_may_differ}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/example-outputs -P ${CMAKE_CURRENT_SOURCE_DIR}/example_outputs.cmake)
  set_tests_properties(docs_example_outputs PROPERTIES LABELS docs TIMEOUT 300)
endif()
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang" AND NOT CMAKE_CROSSCOMPILING)
  add_test(NAME docs_compile_snippets
           COMMAND ${CMAKE_COMMAND} ${_package_env} -DSTANDARD=${_hamilton_script_std}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/snippets -P ${CMAKE_CURRENT_SOURCE_DIR}/compile_snippets.cmake)
  set_tests_properties(docs_compile_snippets PROPERTIES LABELS docs TIMEOUT 300)
endif()
