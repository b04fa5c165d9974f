# SPDX-License-Identifier: MIT
# The API reference (Doxygen): target `docs` (with HAMILTON_BUILD_DOCS=ON) and the CTest test
# docs_reference (label docs, whenever tests are built and doxygen is found). Both fail on any
# Doxygen warning, so every public entity is documented and every comment is well formed.
find_package(Doxygen QUIET)
if(HAMILTON_BUILD_DOCS AND NOT DOXYGEN_FOUND)
  message(FATAL_ERROR "HAMILTON_BUILD_DOCS=ON needs doxygen (Debian: apt-get install doxygen)")
endif()
if(NOT DOXYGEN_FOUND)
  message(STATUS "hamilton: doxygen not found; no API reference and no docs_reference test")
  return()
endif()

set(HAMILTON_DOCS_WARN_AS_ERROR FAIL_ON_WARNINGS CACHE STRING
    "Doxygen's WARN_AS_ERROR for the API reference (NO, YES or FAIL_ON_WARNINGS)")
set(HAMILTON_DOCS_OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/reference)
# The pages: every docs/*.md, and docs/reference.dox (front page, namespaces).
file(GLOB _hamilton_doc_pages CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.md ${CMAKE_CURRENT_SOURCE_DIR}/*.dox)
list(JOIN _hamilton_doc_pages " " HAMILTON_DOCS_PAGES)
configure_file(Doxyfile.in ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile @ONLY)

if(HAMILTON_BUILD_DOCS)
  add_custom_target(docs COMMAND Doxygen::doxygen ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile
                    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} VERBATIM
                    COMMENT "API reference: ${HAMILTON_DOCS_OUTPUT}/html/index.html")
endif()
if(HAMILTON_BUILD_TESTS)
  add_test(NAME docs_reference COMMAND Doxygen::doxygen ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  # Doxygen prints warnings on stderr; FAIL_ON_WARNINGS makes them the exit status, and the regex
  # catches any that a different WARN_AS_ERROR setting would let through.
  set_tests_properties(docs_reference PROPERTIES LABELS docs FAIL_REGULAR_EXPRESSION "warning:|error:")
endif()
