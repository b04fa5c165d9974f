// SPDX-License-Identifier: MIT
// Internal: declarations of the value types for the detail/*_impl.hpp headers. Each public header
// includes its detail header first; the detail templates work on these class templates (complete
// by the time they are instantiated) and reach the public functions by argument-dependent lookup.
#pragma once

namespace hamilton {

template <class T>
struct vec3;
template <class T>
struct quat;
template <class T>
struct mat3;
template <class T>
struct mat4;

}  // namespace hamilton
