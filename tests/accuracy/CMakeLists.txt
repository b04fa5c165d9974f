# SPDX-License-Identifier: MIT
# The accuracy tool (tests/accuracy/accuracy.cpp): CTest runs its quick mode; `accuracy --full`
# regenerates docs/accuracy.md.
include(CheckCXXSourceCompiles)
include(CMakePushCheckState)

# __float128 and libquadmath give the long double rows a wider reference. Declared by hand in
# reference.hpp (clang++ cannot see GCC's <quadmath.h>), so the check links the same way.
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

# -ffast-math: hamilton refuses it (config.hpp) because it deletes the NaN/infinity checks
# and lets the compiler reassociate the small-angle and cancellation-free formulas. These tests run
# the compiler directly: without HAMILTON_ALLOW_FAST_MATH the TU must fail with hamilton's message,
# with it the TU must compile. (docs/accuracy.md lists what breaks when a user opts in.)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set(_fm_cmd ${CMAKE_CXX_COMPILER} -std=c++17 -ffast-math -fsyntax-only
      -I${PROJECT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR}/fast_math_tu.cpp)
  add_test(NAME fast_math_refused COMMAND ${_fm_cmd})
  set_tests_properties(fast_math_refused PROPERTIES LABELS accuracy
                       PASS_REGULAR_EXPRESSION "hamilton: -ffast-math removes the NaN/infinity handling")
  add_test(NAME fast_math_allowed COMMAND ${_fm_cmd} -DHAMILTON_ALLOW_FAST_MATH)
  set_tests_properties(fast_math_allowed PROPERTIES LABELS accuracy)
endif()
