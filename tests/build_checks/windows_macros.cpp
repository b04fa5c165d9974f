// SPDX-License-Identifier: MIT
// Compiled, never run: every public header after function-like min and max macros, as <windows.h>
// defines them unless NOMINMAX is set (and after its empty near and far, and the like). On Windows (MinGW) the real <windows.h> comes first; elsewhere
// the same two macros are defined by hand, after the standard headers, as a game's precompiled
// header would have them. A header that writes std::numeric_limits<T>::max() instead of
// (std::numeric_limits<T>::max)() fails to compile here.
// Every standard (and GLM) header the hamilton headers include, first: <windows.h> comes after the
// standard library in a real project too, and the standard headers are not what is tested here.
#include <cassert>
#include <cerrno>
#include <charconv>
#include <clocale>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <istream>
#include <limits>
#include <optional>
#include <ostream>
#include <random>
#include <string>
#include <string_view>
#include <system_error>
#include <type_traits>
#include <utility>
#if defined(__AVX512F__)
#include <immintrin.h>
#endif
#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#if defined(_WIN32)
#include <windows.h>
#endif
#ifndef min
#define min(a, b) (((a) < (b)) ? (a) : (b))
#endif
#ifndef max
#define max(a, b) (((a) > (b)) ? (a) : (b))
#endif
#if !defined(_WIN32)
// And the object-like macros of <windows.h> (minwindef.h, rpcndr.h, the SAL-era annotations) that
// take ordinary words: a local variable named `near` compiled on Linux and failed under MinGW.
#define near
#define far
#define small char
#define interface struct
#define IN
#define OUT
#define OPTIONAL
#endif

#include <hamilton/hamilton.hpp>
#include <hamilton/constants.hpp>
#include <hamilton/io.hpp>
#include <hamilton/iostream.hpp>
#include <hamilton/random.hpp>
#include <hamilton/glm.hpp>

// The macros are still there, and the headers' inline and template code was instantiated with them.
static_assert(max(1, 2) == 2 && min(1, 2) == 1, "the min/max macros must be in effect");

template <class T>
T windows_macros_use() {
    using namespace hamilton;
    const quat<T> a{T(0.1), T(0.2), T(0.3), T(0.9)};
    const vec3<T> u{T(1), T(2), T(3)}, v{T(0), T(1), T(0)};
    T acc = length(a) + real_part(normalize(a)) + real_part(inverse(a)) + real_part(exp(a)) + real_part(log(a)) +
            real_part(pow(a, T(3))) + real_part(sqrt(a)) + length(u) + normalize(u).x;
    acc += real_part(from_to(u, v)) + real_part(look_rotation(u, v, look_axis::minus_z)) + to_axis_angle(a).angle +
           from_mat3(to_mat3(a)).w + angle_between(a, a) + real_part(swing_twist(a, u).twist);
    acc += to_euler(a, euler_order::zyx, euler_frame::intrinsic).angles.a1 + to_unity_euler_deg(a).x +
           to_unreal_rotator(a).yaw + real_part(slerp(a, a, T(0.5))) + real_part(squad_tangent(a, a, a)) +
           real_part(integrate_world_angular_velocity(a, u, T(1)));
    vec3<T> pts[20] = {};
    rotate(a, pts, pts, 20);
    acc += real_part(convert(a, coordinate_systems::unity, coordinate_systems::unreal)) + pts[0].x;
    const parse_result<T> r = from_string<T>("1e30 + 2i");
    acc += r.value ? real_part(*r.value) : T(0);
    acc += T(to_string(a).size());
    return acc;
}

long double windows_macros_use_all() {
    return static_cast<long double>(windows_macros_use<float>()) +
           static_cast<long double>(windows_macros_use<double>()) + windows_macros_use<long double>();
}
