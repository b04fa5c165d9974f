# SPDX-License-Identifier: MIT
# The accuracy tool (tests/accuracy/accuracy.cpp): CTest runs its quick mode; `accuracy --full`
# regenerates docs/accuracy.md.
include(CheckCXXSourceCompiles)
include(CMakePushCheckState)

# __float128 and libquadmath give the long double rows a wider reference. Declared by hand in
# tests/support/reference.hpp (clang++ cannot see GCC's <quadmath.h>), so the check links the same way.
cmake_push_check_state(RESET)
set(CMAKE_REQUIRED_LIBRARIES quadmath)
check_cxx_source_compiles([=[
extern "C" __float128 sqrtq(__float128);
int main(int argc, char**) { __float128 x = argc; return sqrtq(x) > 1 ? 1 : 0; }
]=] HAMILTON_HAVE_QUADMATH)
cmake_pop_check_state()

add_executable(accuracy accuracy.cpp)
target_link_libraries(accuracy PRIVATE hamilton::hamilton hamilton_project_options)
if(HAMILTON_HAVE_QUADMATH)
  target_compile_definitions(accuracy PRIVATE HAMILTON_ACCURACY_QUAD=1)
  target_link_libraries(accuracy PRIVATE quadmath)
else()
  target_compile_definitions(accuracy PRIVATE HAMILTON_ACCURACY_QUAD=0)
endif()
add_test(NAME accuracy_quick COMMAND accuracy)
set_tests_properties(accuracy_quick PROPERTIES LABELS accuracy TIMEOUT 120)

# Fast math is supported (config.hpp): the headers compile under -ffast-math, -Ofast and
# -ffinite-math-only with no macro, and HAMILTON_REFUSE_FAST_MATH turns the build into hamilton's
# #error. These tests run the compiler directly on fast_math_tu.cpp in each mode. (The whole suite
# runs under -ffast-math in the test-fast-math and test-clang-fast-math presets.)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set(_fm_cmd ${CMAKE_CXX_COMPILER} -std=c++17 -fsyntax-only -Werror -Wall -Wextra
      -I${PROJECT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR}/fast_math_tu.cpp)
  foreach(_mode ffast-math Ofast ffinite-math-only)
    string(MAKE_C_IDENTIFIER ${_mode} _id)
    set(_fm_extra)
    if(_mode STREQUAL "Ofast" AND CMAKE_CXX_COMPILER_ID STREQUAL "Clang"
       AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 18)
      set(_fm_extra -Wno-deprecated-ofast)  # clang 18+ deprecates the flag itself (a driver warning)
    endif()
    add_test(NAME fast_math_compiles_${_id} COMMAND ${_fm_cmd} -${_mode} ${_fm_extra})
    set_tests_properties(fast_math_compiles_${_id} PROPERTIES LABELS accuracy)
  endforeach()
  add_test(NAME fast_math_refused_on_request COMMAND ${_fm_cmd} -ffast-math -DHAMILTON_REFUSE_FAST_MATH)
  set_tests_properties(fast_math_refused_on_request PROPERTIES LABELS accuracy
                       PASS_REGULAR_EXPRESSION "hamilton: fast math refused")
endif()
