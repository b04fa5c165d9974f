# SPDX-License-Identifier: MIT
# cmake -DCPACK=... -DDPKG_DEB=... -DPKG_CONFIG=... -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK=...
#       -DCXX=... -DCXXFLAGS=... -DGENERATOR=... -P deb.cmake
# Builds the .deb with CPack, checks its control fields and contents, extracts it into a temporary
# root and builds consumers against that root only: with find_package and with pkg-config.
cmake_minimum_required(VERSION 3.25)
include(${CMAKE_CURRENT_LIST_DIR}/consumer.cmake)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})

execute_process(COMMAND ${CPACK} --config ${BUILD_DIR}/CPackConfig.cmake -G DEB -B ${WORK}/out
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cpack -G DEB failed:\n${out}\n${err}")
endif()
file(GLOB debs ${WORK}/out/*.deb)
list(LENGTH debs n)
if(NOT n EQUAL 1)
  message(FATAL_ERROR "expected one .deb in ${WORK}/out, found: ${debs}")
endif()
message(STATUS "package: ${debs}")

# Control fields.
foreach(field Package Architecture Depends Maintainer Description)
  execute_process(COMMAND ${DPKG_DEB} -f ${debs} ${field} OUTPUT_VARIABLE value OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(control_${field} "${value}")
  message(STATUS "${field}: ${value}")
endforeach()
if(NOT control_Package STREQUAL "hamilton" OR NOT control_Architecture STREQUAL "all" OR
   NOT control_Depends STREQUAL "" OR control_Maintainer STREQUAL "" OR control_Description STREQUAL "")
  message(FATAL_ERROR "unexpected control fields (want Package hamilton, Architecture all, no Depends)")
endif()

# Contents: every public header of the source tree (by glob), the CMake package, the .pc, the
# licence and the gdb printer, all under /usr; nothing else outside those directories.
execute_process(COMMAND ${DPKG_DEB} -c ${debs} OUTPUT_VARIABLE listing RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "dpkg-deb -c failed")
endif()
file(GLOB_RECURSE headers RELATIVE ${SOURCE_DIR}/include ${SOURCE_DIR}/include/hamilton/*.hpp)
set(required
  usr/share/cmake/hamilton/hamiltonConfig.cmake usr/share/cmake/hamilton/hamiltonConfigVersion.cmake
  usr/share/cmake/hamilton/hamiltonTargets.cmake usr/share/pkgconfig/hamilton.pc
  usr/share/doc/hamilton/copyright usr/share/hamilton/gdb/hamilton_printers.py)
foreach(h IN LISTS headers)
  list(APPEND required usr/include/${h})
endforeach()
foreach(path IN LISTS required)
  string(REPLACE "." "\\." re "${path}")
  if(NOT listing MATCHES " \\./${re}\n")
    message(FATAL_ERROR "the .deb lacks /${path}:\n${listing}")
  endif()
endforeach()
string(REGEX MATCHALL " \\./[^\n]*[^/]\n" files "${listing}")
foreach(f IN LISTS files)
  if(NOT f MATCHES "^ \\./usr/(include/hamilton|share/(cmake/hamilton|pkgconfig|doc/hamilton|hamilton/gdb))/")
    message(FATAL_ERROR "unexpected file in the .deb:${f}")
  endif()
endforeach()

execute_process(COMMAND ${DPKG_DEB} -x ${debs} ${WORK}/root RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "dpkg-deb -x failed")
endif()

# find_package against the extracted root only.
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples/consumer -B ${WORK}/consumer -G ${GENERATOR}
                        -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_CXX_FLAGS=${CXXFLAGS} -DCMAKE_BUILD_TYPE=Release
                        -DCMAKE_PREFIX_PATH=${WORK}/root/usr -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring the find_package consumer failed:\n${out}\n${err}")
endif()
file(STRINGS ${WORK}/consumer/CMakeCache.txt found REGEX "^hamilton_DIR:")
if(NOT found STREQUAL "hamilton_DIR:PATH=${WORK}/root/usr/share/cmake/hamilton")
  message(FATAL_ERROR "find_package found hamilton elsewhere: ${found}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK}/consumer RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "building the find_package consumer failed:\n${out}\n${err}")
endif()
execute_process(COMMAND ${WORK}/consumer/consumer RESULT_VARIABLE rc OUTPUT_VARIABLE out)
message(STATUS "${out}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the find_package consumer failed (${rc})")
endif()

# pkg-config against the root: the .pc says prefix=/usr; the sysroot puts the root in front.
set(PC_DIR ${WORK}/root/usr/share/pkgconfig)
set(SYSROOT ${WORK}/root)
set(EXPECT_CFLAGS "-I${WORK}/root/usr/include")
hamilton_pkg_config_consumer()
