# SPDX-License-Identifier: MIT
# Cross-build for 64-bit Windows with Debian's MinGW-w64 (g++-mingw-w64-x86-64-posix) and run the
# programs under wine64 (Debian's wine64). Used by the test-mingw preset:
#   cmake --workflow --preset test-mingw
# Catch2 and GLM are header-only and taken from the host (/usr/include) through a directory that
# holds only their two folders, so no other host header or library reaches the Windows build.
set(CMAKE_SYSTEM_NAME Windows)
set(CMAKE_SYSTEM_PROCESSOR x86_64)
set(_mingw x86_64-w64-mingw32)
set(CMAKE_C_COMPILER ${_mingw}-gcc-posix)
set(CMAKE_CXX_COMPILER ${_mingw}-g++-posix)
set(CMAKE_RC_COMPILER ${_mingw}-windres)
set(CMAKE_FIND_ROOT_PATH /usr/${_mingw})
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)

# wine finds no MinGW DLLs (libstdc++-6, libgcc_s_seh-1, libwinpthread-1) unless told where they
# are: link the runtime statically instead, so each .exe runs on its own.
set(CMAKE_EXE_LINKER_FLAGS_INIT "-static -static-libgcc -static-libstdc++")
# long double is the 80-bit x87 format here. MinGW-w64's libstdc++ defines __USE_MINGW_ANSI_STDIO=1,
# so printf/strtold are MinGW's own, which handle it (msvcrt's treat long double as double); the
# tests build with that default, as a user's project does.

# Debian installs wine64 as /usr/lib/wine/wine64 (the `wine` launcher picks it for 64-bit .exe).
find_program(HAMILTON_WINE64 NAMES wine64 wine PATHS /usr/lib/wine NO_CMAKE_FIND_ROOT_PATH)
if(HAMILTON_WINE64)
  set(CMAKE_CROSSCOMPILING_EMULATOR ${HAMILTON_WINE64})
endif()

# The test-only header packages, from the host: their config files from /usr, their headers through
# a directory with only catch2/ and glm/ in it (tests/CMakeLists.txt makes it and points the
# imported targets there), never /usr/include itself.
set(Catch2_DIR /usr/lib/cmake/Catch2 CACHE PATH "")
set(glm_DIR /usr/share/cmake/glm CACHE PATH "")
set(HAMILTON_HOST_TEST_HEADERS /usr/include CACHE PATH "Where the host's catch2/ and glm/ headers are")
