// SPDX-License-Identifier: MIT
// Helpers for the rotation and matrix tests: a rotation distance measured in long double, random
// directions, and the GLM matrix bridge (element by element, column-major on both sides).
#pragma once

#include "support.hpp"

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

#include <functional>
#include <initializer_list>
#include <string>

/// CHECK a worst_error against a tolerance, with the worst input as the message.
#define HAMILTON_CHECK_WORST(worst, tolerance) \
    do {                                       \
        INFO((worst).input);                   \
        CHECK((worst).ulps <= (tolerance));    \
    } while (false)
/// HAMILTON_CHECK_WORST of several worst_errors against one tolerance: a failure names the
/// worst_error, its worst input and the line of the call.
#define HAMILTON_CHECK_WORSTS(tolerance, ...) \
    ::hamilton::test::check_worsts((tolerance), #__VA_ARGS__, __FILE__, __LINE__, {__VA_ARGS__})

namespace hamilton::test {

/// HAMILTON_CHECK_WORSTS's body; names is the comma-separated list of the worst_errors' names.
inline void check_worsts(double tolerance, const char* names, const char* file, int line,
                         std::initializer_list<std::reference_wrapper<const worst_error>> worsts) {
    std::string rest = names;
    for (const worst_error& w : worsts) {
        const std::size_t comma = rest.find(',');
        const std::string name = rest.substr(0, comma);
        rest = comma == std::string::npos ? std::string() : rest.substr(rest.find_first_not_of(' ', comma + 1));
        INFO(file << ":" << line << ": " << name << ", worst input " << w.input);
        CHECK(w.ulps <= tolerance);
    }
}

/// The angle (radians, long double) of the rotation between got and want, treating q ≡ -q; both
/// are normalized in long double first, so a non-unit got is judged by its direction only.
template <class T, class R>
long double rotation_distance(const quat<T>& got, const quat<R>& want) {
    const quat<long double> a = normalize(quat<long double>(got)), b = normalize(quat<long double>(want));
    return angle_between(a, b);
}

/// max |q_i - want_i| over the closer of ±got, in ulps of |want| (sign-insensitive error_ulps).
template <class T, class R>
double sign_free_error_ulps(const quat<T>& got, const quat<R>& want) {
    return std::min(error_ulps(got, want), error_ulps(-got, want));
}

/// A random non-zero direction (not unit length: components in [-scale, scale]).
template <class T>
vec3<T> random_direction(rng& g, T scale = T(1)) {
    vec3<T> v;
    do v = random_vec3<T>(g, scale); while (length_squared(v) < scale * scale / T(100));
    return v;
}

// to_glm/from_glm for mat3 and mat4 come from hamilton/glm.hpp (via support.hpp).

/// max |a_ij - b_ij|, in long double.
template <class A, class B>
long double max_abs_diff(const mat3<A>& a, const mat3<B>& b) {
    long double d = 0;
    for (std::size_t i = 0; i < 9; ++i) d = std::max(d, std::fabs((long double)a.data[i] - (long double)b.data[i]));
    return d;
}
/// max |a_ij - b_ij| / eps<T>: matrix error in ulps of 1 (rotation matrices have entries in [-1, 1]).
template <class T, class R>
double error_ulps(const mat3<T>& got, const mat3<R>& want) {
    return static_cast<double>(max_abs_diff(got, want) / (long double)eps<T>);
}

}  // namespace hamilton::test
