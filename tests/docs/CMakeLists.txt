# SPDX-License-Identifier: MIT
# Checked docs (label docs): the outputs pasted into README.md and docs/ are the programs' output,
# and the README's code blocks marked <!-- compile --> compile and run.
if(HAMILTON_BUILD_EXAMPLES)
  file(GLOB _doc_examples CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/*.cpp)
  list(GET _doc_examples 0 _first)
  get_filename_component(_first ${_first} NAME_WE)
  add_test(NAME docs_example_outputs
           COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DEXAMPLES_DIR=$<TARGET_FILE_DIR:${_first}>
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/example-outputs -P ${CMAKE_CURRENT_SOURCE_DIR}/example_outputs.cmake)
  set_tests_properties(docs_example_outputs PROPERTIES LABELS docs TIMEOUT 300)
endif()
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  add_test(NAME docs_compile_snippets
           COMMAND ${CMAKE_COMMAND} ${_package_env} -DSTANDARD=${_hamilton_script_std}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/snippets -P ${CMAKE_CURRENT_SOURCE_DIR}/compile_snippets.cmake)
  set_tests_properties(docs_compile_snippets PROPERTIES LABELS docs TIMEOUT 300)
endif()
