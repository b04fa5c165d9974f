// SPDX-License-Identifier: MIT
// Every configuration knob of hamilton, in one place. Define a knob before the first hamilton
// include (or on the command line); README "Configuration" lists them with their defaults.
//
//   HAMILTON_ASSERT(condition)  precondition check; default assert(condition). Redefine it to a
//                               project's own handler, or to nothing to compile the checks out.
//   HAMILTON_REFUSE_FAST_MATH   turn a fast-math build (-ffast-math, -Ofast, -ffinite-math-only,
//                               MSVC /fp:fast) into an #error; fast math is supported by default.
//   HAMILTON_NO_GNU_VECTORS     batch.hpp: plain loops everywhere, no GNU vector types (the g++
//                               AVX-512 path and its streaming stores, and the lane kernels of
//                               compose, nlerp, the pairs forms and slerp's copies), and
//                               to_mat3 and to_mat4 (float; double with AVX) and clang's float
//                               a * b in scalar code; the same bits where nothing contracts.
//
// Every other HAMILTON_DETAIL_* macro is internal and may change without notice.
#pragma once

// Preconditions are checked by HAMILTON_ASSERT, which defaults to assert() and may be redefined
// (before the first hamilton include) to a project's own handler or to nothing.
#ifndef HAMILTON_ASSERT
#include <cassert>
#define HAMILTON_ASSERT(condition) assert(condition)
#endif

// Fast math (-ffast-math, -Ofast, -ffinite-math-only; MSVC /fp:fast) is supported: NaN and infinity
// are read from the bits (detail/fp.hpp), so the documented answers survive; README "Fast math"
// states what does not (subnormals under flush-to-zero, signed zeros, bitwise equalities). A
// project that wants the old refusal defines HAMILTON_REFUSE_FAST_MATH.
#if defined(__FAST_MATH__) || (defined(__FINITE_MATH_ONLY__) && __FINITE_MATH_ONLY__) || defined(_M_FP_FAST)
#define HAMILTON_DETAIL_FAST_MATH 1
#else
#define HAMILTON_DETAIL_FAST_MATH 0
#endif
#if defined(HAMILTON_REFUSE_FAST_MATH) && \
    (defined(__FAST_MATH__) || (defined(__FINITE_MATH_ONLY__) && __FINITE_MATH_ONLY__) || defined(_M_FP_FAST))
#error "hamilton: fast math refused (HAMILTON_REFUSE_FAST_MATH is defined): it removes IEEE NaN, infinity, signed-zero and subnormal semantics (see README, 'Fast math')."
#endif
