// SPDX-License-Identifier: MIT
// Every configuration knob of hamilton, in one place. Define a knob before the first hamilton
// include (or on the command line); README "Configuration" lists them with their defaults.
//
//   HAMILTON_ASSERT(condition)  precondition check; default assert(condition). Redefine it to a
//                               project's own handler, or to nothing to compile the checks out.
//   HAMILTON_ALLOW_FAST_MATH    build under -ffast-math anyway (refused by default, see below).
//   HAMILTON_NO_GNU_VECTORS     batch.hpp: use the plain loops also where g++ with AVX-512 would
//                               take the GNU-vector path and its streaming stores.
//
// Every other HAMILTON_DETAIL_* macro is internal and may change without notice.
#pragma once

// Preconditions are checked by HAMILTON_ASSERT, which defaults to assert() and may be redefined
// (before the first hamilton include) to a project's own handler or to nothing.
#ifndef HAMILTON_ASSERT
#include <cassert>
#define HAMILTON_ASSERT(condition) assert(condition)
#endif

// Fast-math lets the compiler assume no NaN or infinity exists, which deletes the checks that give
// degenerate input its documented answer. Refuse it unless the user says they accept that.
#if defined(__FAST_MATH__) && !defined(HAMILTON_ALLOW_FAST_MATH)
#error "hamilton: -ffast-math removes the NaN/infinity handling and small-angle branches this library documents; define HAMILTON_ALLOW_FAST_MATH to build anyway (see README, 'Fast math')."
#endif
