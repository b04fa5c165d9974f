# SPDX-License-Identifier: MIT
# cmake -DPKG_CONFIG=... -DPREFIX=<test install prefix> -DCXX=... -DCXXFLAGS=... -DSOURCE_DIR=...
#       -DWORK=... -P pkg_config.cmake
# The installed hamilton.pc names the install prefix and builds a consumer.
cmake_minimum_required(VERSION 3.25)
include(${CMAKE_CURRENT_LIST_DIR}/consumer.cmake)
set(PC_DIR ${PREFIX}/share/pkgconfig)
set(EXPECT_CFLAGS "-I${PREFIX}/include")
hamilton_pkg_config_consumer()
