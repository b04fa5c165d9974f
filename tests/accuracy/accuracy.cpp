// SPDX-License-Identifier: MIT
// The accuracy tool: measures the largest error of every public hamilton function, for float, double
// and long double, against a wider reference (tests/support/reference.hpp, shared with the tests),
// over named input domains, and fails if any measurement exceeds the bound promised in the table
// `bounds` below (the one place bounds live). It prints the Markdown table that docs/accuracy.md carries.
//
//   accuracy              quick mode (CTest): a few thousand samples per cell
//   accuracy --full       a million samples per cell (minutes); regenerates docs/accuracy.md
//   accuracy --samples N  N samples per cell
//   accuracy --out FILE   also write the Markdown report to FILE
//   accuracy --only A,B   only the rows whose function name contains A or B (with --full: the
//                         bounds of a few new rows without the whole run)
//
// Errors are in ulps of the result's magnitude: max over components |got - ref| / (eps_T * |ref|),
// with |ref| the quaternion or vector length (|a| |b| for dot, cross and products, whose result can
// cancel; the largest column length for matrices). Angles are in radians: to_axis_angle and the
// Euler middle angle in ulps of the angle, angle_between in eps_T rad (absolute), see there.
#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <initializer_list>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <hamilton/batch.hpp>
#include <hamilton/decompose.hpp>
#include <hamilton/estimation.hpp>
#include <hamilton/euler.hpp>
#include <hamilton/hamilton.hpp>
#include <hamilton/interpolation.hpp>

#include "../support/reference.hpp"

namespace hamilton::accuracy {
using namespace hamilton::ref_math;
namespace {

// ---------------------------------------------------------------------------------------------
// The bounds: what the code achieves. Each is the largest error measured over the three types by
// `accuracy --full` (10^6 samples per cell; quick mode's samples are the first of the same
// sequences), times 1.1, rounded up to the next of 0.5, 1, 1.5, 2, 3, 4, 6, 8, 12, 16, ...; +, a * s and a / s are
// one correctly rounded operation per component, so exactly 0.5. Never widened to make a change
// pass: a change that exceeds one is a regression to fix. Units as the row's `unit`. A measured
// cell without a row here fails, and so does a row that measures nothing.
struct bound_row {
    const char* function;
    const char* domain;
    double f, d, l;  // float, double, long double
};
constexpr bound_row bounds[] = {
    // function                                 domain                 float  double long double
    {"a + b",                                   "general",             0.5, 0.5, 0.5},
    {"a * s",                                   "general",             0.5, 0.5, 0.5},
    {"a / s",                                   "general",             0.5, 0.5, 0.5},
    {"from_wxyz",                               "general",             0, 0, 0},
    {"a * b",                                   "unit",                1.5, 1.5, 1.5},
    {"a * b",                                   "general",             2, 2, 2},
    {"a / b",                                   "general",             3, 3, 3},
    {"left_divide",                             "general",             3, 3, 3},
    {"dot",                                     "general",             2, 2, 2},
    {"length",                                  "unit",                1.5, 1.5, 1.5},
    {"length",                                  "general",             1.5, 1.5, 1.5},
    {"normalize",                               "unit",                1.5, 1.5, 1.5},
    {"normalize",                               "general",             1.5, 1.5, 1.5},
    {"inverse",                                 "general",             2, 2, 2},
    {"exp",                                     "unit",                1.5, 1.5, 1.5},
    {"exp",                                     "moderate",            12, 12, 12},
    {"exp",                                     "tiny angle",          1.5, 1.5, 1.5},
    {"exp",                                     "near pi",             4, 4, 4},
    {"log",                                     "unit",                3, 3, 3},
    {"log",                                     "general",             2, 2, 2},
    {"log",                                     "tiny angle",          1.5, 1.5, 1.5},
    {"log",                                     "near pi",             1.5, 1.5, 1.5},
    {"log",                                     "near -real",          2, 2, 2},
    {"pow",                                     "unit",                8, 8, 8},
    {"pow",                                     "moderate",            8, 8, 8},
    {"pow",                                     "tiny angle",          2, 2, 2},
    {"pow",                                     "near -real",          8, 8, 8},
    {"sqrt",                                    "unit",                2, 2, 2},
    {"sqrt",                                    "general",             2, 2, 2},
    {"sqrt",                                    "near -real",          3, 3, 3},
    {"vec3 cross",                              "general",             1.5, 1.5, 1.5},
    {"vec3 dot",                                "general",             1.5, 1.5, 1.5},
    {"vec3 length",                             "general",             1.5, 1.5, 1.5},
    {"vec3 normalize",                          "general",             1.5, 1.5, 1.5},
    {"from_axis_angle",                         "general",             2, 2, 2},
    {"from_axis_angle",                         "tiny angle",          0.5, 0.5, 0.5},
    {"from_axis_angle",                         "near pi",             1.5, 1.5, 1.5},
    {"rotate",                                  "unit",                8, 8, 8},
    {"rotate",                                  "tiny angle",          1.5, 1.5, 1.5},
    {"rotate",                                  "near pi",             8, 8, 8},
    {"rotate (length kept)",                    "unit",                8, 8, 8},
    {"rotate_sandwich",                         "general",             3, 3, 3},
    {"rotate_about",                            "unit",                6, 6, 6},
    {"to_mat3",                                 "unit",                4, 4, 4},
    {"to_mat3",                                 "general",             4, 4, 4},
    {"to_mat3",                                 "tiny angle",          0.5, 0.5, 0.5},
    {"to_mat3",                                 "near pi",             4, 4, 4},
    {"to_mat3 * v",                             "unit",                4, 4, 4},
    {"transform_point",                         "unit",                4, 4, 4},
    {"determinant(to_mat3)",                    "unit",                8, 8, 8},
    {"to_axis_angle: angle",                    "unit",                2, 2, 2},
    {"to_axis_angle: axis",                     "unit",                1.5, 1.5, 1.5},
    {"to_axis_angle: angle",                    "tiny angle",          2, 2, 2},
    {"to_axis_angle: axis",                     "tiny angle",          1.5, 1.5, 1.5},
    {"to_axis_angle: angle",                    "near pi",             0.5, 0.5, 0.5},
    {"to_axis_angle: axis",                     "near pi",             1, 1, 1},
    {"from_mat3",                               "unit",                1.5, 1.5, 1.5},
    {"from_mat3",                               "tiny angle",          1, 1, 1},
    {"from_mat3",                               "near pi",             2, 2, 2},
    {"from_to",                                 "unit, <= 120 deg",    2, 2, 2},
    {"from_to",                                 "near parallel",       1, 1, 1},
    {"from_to (maps u to v)",                   "unit",                4, 4, 4},
    {"from_to (maps u to v)",                   "near parallel",       1, 1, 1},
    {"from_to (maps u to v)",                   "near opposite",       3, 3, 3},
    {"angle_between",                           "unit",                6, 6, 6},
    {"angle_between",                           "tiny angle",          0.5, 0.5, 0.5},
    {"angle_between",                           "near pi",             6, 6, 6},
    {"angle_between",                           "near -q",             0.5, 0.5, 0.5},
    {"swing_twist (swing * twist)",             "unit",                4, 4, 4},
    {"slerp",                                   "unit",                3, 3, 3},
    {"slerp",                                   "near equal",          3, 3, 3},
    {"slerp",                                   "near opposite",       3, 3, 3},
    {"slerp_no_flip",                           "unit",                3, 3, 3},
    {"slerp_no_flip",                           "near equal",          3, 3, 3},
    {"nlerp",                                   "unit",                1.5, 1.5, 1.5},
    {"nlerp",                                   "near opposite",       1.5, 1.5, 1.5},
    {"integrate_world_angular_velocity",        "unit",                2, 2, 2},
    {"from_euler",                              "unit",                2, 2, 2},
    {"from_euler(to_euler(q))",                 "unit",                4, 4, 4},
    {"from_euler(to_euler(q))",                 "near gimbal lock",    6, 6, 6},
    {"to_euler: middle angle",                  "near gimbal lock",    6, 6, 6},
    // Rotation vectors, motion, estimation and decomposition (rotation.hpp, interpolation.hpp,
    // estimation.hpp, decompose.hpp). Bounds by the same rule, from `accuracy --full --only` with
    // these rows' names (10^6 samples per cell).
    {"from_rotation_vector",                    "angle in [0, pi]",            2, 2, 2},
    {"from_rotation_vector",                    "tiny angle",          0.5, 0.5, 0.5},
    {"from_rotation_vector",                    "near pi",             2, 2, 2},
    {"to_rotation_vector",                      "angle in [0, pi]",            2, 2, 2},
    {"to_rotation_vector",                      "tiny angle",          2, 2, 2},
    {"to_rotation_vector",                      "near pi",             2, 2, 2},
    {"world_angular_velocity",                  "0.1 to 3.1 rad apart",            12, 12, 12},
    {"local_angular_velocity",                  "0.1 to 3.1 rad apart",            12, 12, 12},
    {"rotate_towards",                          "unit",                4, 4, 4},
    {"rotation_spline",                         "uneven keys",         16, 16, 16},
    {"average_rotation",                        "clustered",           3, 3, 3},
    {"align_vectors",                           "clustered",           64, 64, 64},
    {"align_vectors: rssd",                     "clustered",           6, 6, 6},
    {"try_decompose_trs: rotation",             "TRS",                 3, 3, 3},
    {"try_decompose_trs: scale",                "TRS",                 1.5, 1.5, 1.5},
    {"batch rotate (AoS, 64 points)",           "unit",                6, 6, 6},
    {"dualquat a * b",                          "rigid",               8, 8, 8},
    {"dualquat transform_point",                "rigid",               4, 4, 4},
    {"dualquat translation",                    "rigid",               3, 3, 3},
    {"dualquat normalize",                      "non-unit",            1.5, 1.5, 1.5},
    {"dualquat to_mat4",                        "rigid",               4, 4, 4},
    {"dualquat from_mat4",                      "rigid",               3, 3, 3},
    {"dualquat to_screw: angle",                "rigid",               2, 2, 2},
    {"dualquat to_screw: pitch",                "rigid",               4, 4, 4},
    {"dualquat sclerp",                         "rigid",               8, 8, 8},
    {"dualquat sclerp",                         "tiny angle",          4, 4, 4},
    {"dualquat sclerp",                         "near pi",             12, 12, 12},
    {"dualquat sclerp",                         "pure translation",    12, 12, 12},
    {"dualquat blend (skin_points, 4 bones)",   "rigid",               16, 16, 16},
    // Drift (run_drift): max | |q| - 1 | over 10^6 compositions, deterministic per type.
    {"drift: normalize every step",             "1e6 steps",           2, 3, 3},
    {"drift: normalize every 1000",             "1e6 steps",           384, 256, 256},
    {"drift: never normalize",                  "1e6 steps",           32768, 262144, 196608},
};

// Builds where a bound above cannot hold, each named with its own bound and the reason. Only the
// named build uses the row (it replaces the row above there); everywhere else the table above
// holds unchanged. A row whose build is active but that measures nothing fails like any other.
struct build_bound_row {
    bool active;           // this build is the one named
    const char* build;     // its name, printed with a failure
    bound_row bound;       // replaces the row of the same function and domain
    const char* why;
};
#if defined(__MINGW32__)
constexpr bool build_mingw = true;
#else
constexpr bool build_mingw = false;
#endif
#if defined(__FMA__) || defined(__aarch64__)
constexpr bool build_fma = true;  // the compiler may contract a * b + c (g++ does across statements)
#else
constexpr bool build_fma = false;
#endif
#if defined(__FAST_MATH__) || (defined(__FINITE_MATH_ONLY__) && __FINITE_MATH_ONLY__)
constexpr bool build_fast_math = true;  // reciprocals, rsqrt + Newton, reassociation, no signed zeros
#else
constexpr bool build_fast_math = false;
#endif
#if (defined(__FAST_MATH__) || (defined(__FINITE_MATH_ONLY__) && __FINITE_MATH_ONLY__)) && defined(__clang__)
constexpr bool build_clang_fast_math = true;  // also float sqrt as rsqrt and a Newton step
#else
constexpr bool build_clang_fast_math = false;
#endif
constexpr build_bound_row build_bounds[] = {
    // FMA contraction changes the rounding of every product q * step, and so the random walk of
    // |q|: 4.0e4 ulps in float at -O3 -march=native (README "FMA"), against 2.64e4 without.
    {build_fma, "FMA contraction", {"drift: never normalize", "1e6 steps", 49152, 262144, 196608},
     "a different rounding walk, not a larger error per step"},
    // MinGW-w64's long double libm (its own x87 powl/atan2l/sincosl, not glibc's) is less accurate
    // just off the negative real axis: measured 8.96 ulps (quick mode) under wine.
    {build_mingw, "MinGW-w64 (long double libm of the MinGW runtime)",
     {"pow", "near -real", 8, 8, 12}, "the runtime's powl, atan2l, sinl, cosl"},
    // Fast math (docs/platforms.md, "Fast math"): the compiler divides through a reciprocal
    // (x / s = x · (1/s): two roundings), computes 1/sqrt as rsqrt and a Newton step (g++, float) and
    // reassociates, so the half-ulp and one-ulp rows gain about an ulp. Measured in quick mode with
    // g++ 12 -ffast-math (a / s 0.80, to_axis_angle axis 1.65 and 1.19, from_mat3 1.06, from_to
    // 1.09, angle_between 0.60, rotation_spline 25.4), each bound about 1.5 times that.
    {build_fast_math, "fast math", {"a / s", "general", 1.25, 1.25, 1.25}, "x / s is x · (1/s)"},
    {build_fast_math, "fast math", {"log", "tiny angle", 2.5, 2.5, 2.5}, "reciprocals and rsqrt"},
    {build_fast_math, "fast math", {"to_axis_angle: axis", "tiny angle", 2.5, 2.5, 2.5}, "rsqrt in normalize"},
    {build_fast_math, "fast math", {"to_axis_angle: axis", "near pi", 2, 2, 2}, "rsqrt in normalize"},
    {build_fast_math, "fast math", {"from_mat3", "tiny angle", 1.75, 1.75, 1.75}, "reciprocals"},
    {build_fast_math, "fast math", {"from_to", "near parallel", 1.75, 1.75, 1.75}, "rsqrt in normalize"},
    {build_fast_math, "fast math", {"angle_between", "tiny angle", 1, 1, 1}, "reassociated sums"},
    {build_fast_math, "fast math", {"angle_between", "near -q", 1, 1, 1}, "reassociated sums"},
    {build_fast_math, "fast math", {"rotation_spline", "uneven keys", 40, 40, 40}, "reciprocals of the key spacing"},
    // clang -ffast-math also computes a float sqrt as rsqrt and a Newton step (about an ulp where
    // sqrtss gives half of one). Measured in quick mode with clang 14 -O2 -ffast-math: exp near pi
    // (float) 4.12, log near pi (double) 1.56, pow tiny angle (float) 2.64, from_rotation_vector
    // near pi (float) 2.02, try_decompose_trs scale (float) 1.66; each bound about 1.5 times that.
    {build_clang_fast_math, "clang fast math", {"exp", "near pi", 6, 4, 4}, "float sqrt as rsqrt + Newton"},
    {build_clang_fast_math, "clang fast math", {"log", "near pi", 1.5, 2.5, 1.5}, "reassociated sums, reciprocals"},
    {build_clang_fast_math, "clang fast math", {"pow", "tiny angle", 4, 2, 2}, "float sqrt as rsqrt + Newton"},
    {build_clang_fast_math, "clang fast math", {"from_rotation_vector", "near pi", 3, 2, 2}, "float sqrt as rsqrt + Newton"},
    {build_clang_fast_math, "clang fast math", {"try_decompose_trs: scale", "TRS", 2.5, 1.5, 1.5}, "float sqrt as rsqrt + Newton"},
};

// Domain descriptions, printed under the table.
constexpr const char* domain_legend[][2] = {
    {"unit", "random unit quaternions (uniform components in [-1, 1], |q| >= 0.1, normalized in T), "
             "and for vectors, components uniform in [-1, 1]"},
    {"general", "random direction, |q| = 10^u with u uniform in [-E, E], E = 0.9 log10(max) for "
                "one-argument functions (float 34, double 277, long double 4438) and half that for "
                "two-argument ones, so the result stays finite"},
    {"moderate", "random direction, |q| = 10^u, u uniform in [-3, 1] (exp and pow, whose result "
                 "overflows beyond); pow exponents uniform in [-3, 3]"},
    {"tiny angle", "unit rotations by 10^u rad, u uniform in [-10, -3]; for exp, pure vectors of "
                   "that length plus a real part in [-1, 1]"},
    {"near pi", "unit rotations by pi - 10^u rad, u uniform in [-10, -3]"},
    {"near -real", "|q| = 10^u (u in [-2, 2]) times -1 + a vector part of relative size 10^v, v in "
                   "[-10, -3]: just off the branch cut of log, sqrt, pow"},
    {"near equal", "slerp and nlerp: b = a times a rotation by 10^u rad, u in [-10, -3]; t uniform in [0, 1]"},
    {"near opposite", "slerp, nlerp: b = -(a times a rotation by 10^u rad), u in [-10, -3] (the shortest-arc "
                      "flip); from_to: v = -(u turned by 10^u rad), lengths 10^[-3, 3]"},
    {"near parallel", "from_to: v = u turned by 10^u rad (u in [-10, -3]), lengths 10^[-3, 3]"},
    {"unit, <= 120 deg", "from_to: random directions with lengths 10^[-3, 3], at most 120 degrees apart"},
    {"near -q", "angle_between: b = -(a times a rotation by 10^u rad), u in [-10, -3]"},
    {"near gimbal lock", "Euler angles: all 12 orders in both frames in turn; outer angles uniform in "
                         "(-pi, pi], middle angle 10^u rad (u in [-10, -3]) from its lock value "
                         "(+-pi/2, or 0 and pi for proper Euler orders); the quaternion built in long "
                         "double and rounded to T"},
    {"rigid", "dual quaternions: from_rotation_translation of a unit quaternion (as 'unit') and a "
              "translation with components uniform in [-10, 10], in T; points in [-1, 1]; errors of a "
              "dual quaternion's dual part and of points are in ulps of |real| + |dual| and |p| + |t|"},
    {"non-unit", "a rigid motion scaled by 10^u (u in [-3, 3]) plus a dual part along the real part "
                 "(uniform in [-1, 1] times the scale): normalize's input"},
    {"pure translation", "sclerp between two rigid motions with the same rotation"},
    {"tiny angle, near pi (sclerp)", "sclerp from a 'rigid' a to b = a times a screw by 10^u or pi - 10^u rad "
                                     "(u in [-10, -3]) about a random line through a point in [-5, 5]^3, pitch in "
                                     "[-5, 5]; near pi, the reference takes the path the function took (the shortest "
                                     "path's sign is decided by the rounding of a.real . b.real there)"},
    {"angle in [0, pi]", "rotation vectors: a random axis times an angle uniform in [0, pi] (for "
                         "to_rotation_vector the rotation by it, rounded to T, either sign)"},
    {"0.1 to 3.1 rad apart", "angular velocity: q0 random unit, q1 = q0 turned by 0.1 .. 3.1 rad about a "
                             "random axis (in long double, rounded to T), dt = 1/60; ulps of |omega|"},
    {"uneven keys", "rotation_spline: 4 keys, each the previous turned by 0 .. 1.5 rad, durations 0.05 .. 2, "
                    "t uniform in the middle segment; reference: the same templates in long double "
                    "(rounding only; no long double row, whose reference type hamilton cannot instantiate)"},
    {"TRS", "try_decompose_trs: T R S with R random unit and scales 10^[-3, 3] of either sign, composed in the "
            "reference type and rounded to T; rotation compared as matrices (ulps of 1), |scale| relative"},
    {"clustered", "average_rotation: 3 to 40 unit samples a random centre turned by rotation vectors "
                  "with components uniform in [-0.3, 0.3], random signs, weights uniform in [0.1, 2]; "
                  "align_vectors: 3 to 40 pairs, b uniform in [-2, 2]^3, a = R b (in the reference type) plus "
                  "noise uniform in [-0.05, 0.05]^3, rounded to T; the reference is the dominant eigenvector "
                  "of the same 4x4 matrix summed in the reference type (powers of the shifted matrix); rssd in "
                  "ulps of sqrt(sum |a_i|^2)"},
    {"1e6 steps", "q <- q * step 10^6 times, the steps cycling through 4096 random rotations by "
                  "10^-3 rad (unit quaternions rounded to T); the error is max | |q| - 1 | over the run, "
                  "before any renormalization, in ulps"},
};

// ---------------------------------------------------------------------------------------------
struct options {
    long samples = 4000;
    bool full = false;
    const char* out = nullptr;
    const char* only = nullptr;  // comma-separated substrings of function names; null: all rows
};

/// Whether --only selects the row of `function`.
bool selected(const options& opt, const std::string& function) {
    if (opt.only == nullptr) return true;
    const std::string list = opt.only;
    std::size_t start = 0;
    while (start <= list.size()) {
        const std::size_t end = std::min(list.find(',', start), list.size());
        const std::string token = list.substr(start, end - start);
        if (!token.empty() && function.find(token) != std::string::npos) return true;
        start = end + 1;
    }
    return false;
}

struct result {
    std::string function, domain, unit;
    double max[3] = {-1, -1, -1};  // per type; -1 = not measured
    long n = 0;
};
std::vector<result> results;

result& row(const std::string& function, const std::string& domain, const std::string& unit) {
    for (result& r : results)
        if (r.function == function && r.domain == domain) return r;
    results.push_back({function, domain, unit, {-1, -1, -1}, 0});
    return results.back();
}

template <class T>
constexpr int type_index = std::is_same_v<T, float> ? 0 : std::is_same_v<T, double> ? 1 : 2;
constexpr const char* type_names[3] = {"float", "double", "long double"};

// A seed per (function, domain, type), so adding a row never changes another row's samples.
std::uint64_t seed_of(const std::string& a, const std::string& b, int t) {
    std::uint64_t h = 1469598103934665603ull;
    for (char c : a + "|" + b) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
    return h + static_cast<std::uint64_t>(t);
}

using rng = std::mt19937_64;
/// Uniform in [lo, hi), reproducible across standard libraries.
long double uniform(rng& g, long double lo, long double hi) {
    return lo + (hi - lo) * static_cast<long double>(g() >> 11) * 0x1.0p-53L;
}
long double pow10(long double u) { return std::pow(10.0L, u); }

template <class T>
T max_exp10() {
    return static_cast<T>(std::log10(std::numeric_limits<T>::max()));
}

template <class T>
vec3<T> random_vec(rng& g, long double scale = 1) {
    return {static_cast<T>(uniform(g, -scale, scale)), static_cast<T>(uniform(g, -scale, scale)),
            static_cast<T>(uniform(g, -scale, scale))};
}
template <class T>
vec3<long double> random_axis(rng& g) {
    vec3<long double> a;
    do a = random_vec<long double>(g); while (length_squared(a) < 0.01L || length_squared(a) > 1);
    return normalize(a);
}
template <class T>
quat<T> unit_q(rng& g) {
    quat<T> q;
    do q = {static_cast<T>(uniform(g, -1, 1)), static_cast<T>(uniform(g, -1, 1)),
            static_cast<T>(uniform(g, -1, 1)), static_cast<T>(uniform(g, -1, 1))};
    while (length_squared(q) < T(0.01));
    return normalize(q);
}
/// A unit quaternion in long double, then scaled by magnitude and rounded to T.
template <class T>
quat<T> scaled_q(rng& g, long double magnitude) {
    const quat<long double> u = unit_q<long double>(g);
    return quat<T>(u * magnitude);
}
template <class T>
quat<T> general_q(rng& g, int arguments) {
    const long double k = 0.9L * max_exp10<T>() / arguments;
    return scaled_q<T>(g, pow10(uniform(g, -k, k)));
}
template <class T>
vec3<T> general_v(rng& g, int arguments) {
    const long double k = 0.9L * max_exp10<T>() / arguments;
    const vec3<long double> a = random_axis<T>(g);
    return vec3<T>(a * pow10(uniform(g, -k, k)));
}
template <class T>
quat<T> moderate_q(rng& g) {
    return scaled_q<T>(g, pow10(uniform(g, -3, 1)));
}
/// The rotation by angle about a random axis, computed in long double and rounded to T.
template <class T>
quat<T> rotation_by(rng& g, long double angle) {
    return quat<T>(from_axis_angle(random_axis<T>(g), angle));
}
long double tiny_angle(rng& g) { return pow10(uniform(g, -10, -3)); }
long double near_pi_angle(rng& g) { return hamilton::pi<long double> - pow10(uniform(g, -10, -3)); }
template <class T>
quat<T> near_negreal_q(rng& g) {
    const vec3<long double> v = random_axis<T>(g) * pow10(uniform(g, -10, -3));
    return quat<T>(quat<long double>(v, -1) * pow10(uniform(g, -2, 2)));
}

// ---------------------------------------------------------------------------------------------
// Error measures.
template <class T, class R>
double ulps_of(R abs_err, R magnitude) {
    const R m = r_max(magnitude, R(std::numeric_limits<T>::min()));
    return static_cast<double>(static_cast<long double>(abs_err / (m * R(std::numeric_limits<T>::epsilon()))));
}
template <class T>
bool finite(T v) {
    return std::isfinite(v);
}
template <class T, class R>
double err(const quat<T>& got, const rq<R>& want, R magnitude) {
    if (!finite(got.x) || !finite(got.y) || !finite(got.z) || !finite(got.w))
        return std::numeric_limits<double>::infinity();
    return ulps_of<T>(max_abs(widen<R>(got) - want), magnitude);
}
template <class T, class R>
double err(const quat<T>& got, const rq<R>& want) {
    return err(got, want, length(want));
}
template <class T, class R>
double err(const vec3<T>& got, const rv<R>& want, R magnitude) {
    if (!finite(got.x) || !finite(got.y) || !finite(got.z)) return std::numeric_limits<double>::infinity();
    return ulps_of<T>(max_abs(widen<R>(got) - want), magnitude);
}
template <class T, class R>
double err(const vec3<T>& got, const rv<R>& want) {
    return err(got, want, length(want));
}
template <class T, class R>
double err(T got, R want, R magnitude) {
    if (!finite(got)) return std::numeric_limits<double>::infinity();
    return ulps_of<T>(r_abs(R(got) - want), magnitude);
}
template <class T, class R>
double err(const mat3<T>& got, const rm3<R>& want) {
    double e = 0;
    R mag(0);
    for (int c = 0; c < 3; ++c) mag = r_max(mag, length(want.c[c]));
    for (int c = 0; c < 3; ++c) {
        const vec3<T> col = got.column(static_cast<std::size_t>(c));
        e = std::max(e, err(col, want.c[c], mag));
    }
    return e;
}

// ---------------------------------------------------------------------------------------------
template <class T>
struct runner {
    using R = ref_t<T>;
    const options& opt;

    /// Runs f(g) -> error for opt.samples samples and records the largest.
    template <class F>
    void run(const char* function, const char* domain, F f, const char* unit = "ulps") {
        if (!selected(opt, function)) return;
        rng g(seed_of(function, domain, type_index<T>));
        double mx = 0;
        for (long i = 0; i < opt.samples; ++i) {
            const double e = f(g);
            if (!(e <= mx)) mx = std::isnan(e) ? std::numeric_limits<double>::infinity() : e;
        }
        result& r = row(function, domain, unit);
        r.max[type_index<T>] = mx;
        r.n = opt.samples;
    }

    // The named quaternion domains, as generators.
    static quat<T> gen_unit(rng& g) { return unit_q<T>(g); }
    static quat<T> gen_general(rng& g) { return general_q<T>(g, 1); }
    static quat<T> gen_tiny(rng& g) { return rotation_by<T>(g, tiny_angle(g)); }
    static quat<T> gen_near_pi(rng& g) { return rotation_by<T>(g, near_pi_angle(g)); }
    static quat<T> gen_near_negreal(rng& g) { return near_negreal_q<T>(g); }
    using generator = quat<T> (*)(rng&);
    struct named_domain {
        const char* name;
        generator gen;
    };

    /// Measures got(q) against want(q widened to R) on each of the domains.
    template <class F, class G>
    void over(const char* function, std::initializer_list<named_domain> domains, F got, G want) {
        for (const named_domain& d : domains) {
            const generator gen = d.gen;
            run(function, d.name, [gen, got, want](rng& g) {
                const quat<T> a = gen(g);
                return err(got(a), want(widen<R>(a)));
            });
        }
    }

    void all() {
        core();
        functions();
        vectors();
        rotations();
        rotation_queries();
        interpolation();
        euler();
        batch();
        dual_quaternions();
        drift();
        motion_estimation();
    }

    void core() {
        run("a + b", "general", [](rng& g) {
            const quat<T> a = general_q<T>(g, 2), b = general_q<T>(g, 2);
            return err(a + b, widen<R>(a) + widen<R>(b));
        });
        run("a * s", "general", [](rng& g) {
            const quat<T> a = general_q<T>(g, 2);
            const T s = general_q<T>(g, 2).w;
            return err(a * s, widen<R>(a) * R(s));
        });
        run("a / s", "general", [](rng& g) {
            const quat<T> a = general_q<T>(g, 2);
            T s;
            do s = general_q<T>(g, 2).w; while (s == T(0));
            return err(a / s, widen<R>(a) * (R(1) / R(s)), length(widen<R>(a)) / r_abs(R(s)));
        });
        // from_wxyz only places components: exact, against the reference built field by field.
        run("from_wxyz", "general", [](rng& g) {
            const quat<T> a = general_q<T>(g, 2);
            rq<R> want;
            want.x = R(a.x);
            want.y = R(a.y);
            want.z = R(a.z);
            want.w = R(a.w);
            return err(from_wxyz(a.w, a.x, a.y, a.z), want);
        });
        run("a * b", "unit", [](rng& g) {
            const quat<T> a = unit_q<T>(g), b = unit_q<T>(g);
            return err(a * b, widen<R>(a) * widen<R>(b), length(widen<R>(a)) * length(widen<R>(b)));
        });
        run("a * b", "general", [](rng& g) {
            const quat<T> a = general_q<T>(g, 2), b = general_q<T>(g, 2);
            return err(a * b, widen<R>(a) * widen<R>(b), length(widen<R>(a)) * length(widen<R>(b)));
        });
        run("a / b", "general", [](rng& g) {
            const quat<T> a = general_q<T>(g, 2), b = general_q<T>(g, 2);
            return err(a / b, widen<R>(a) * inverse(widen<R>(b)));
        });
        run("left_divide", "general", [](rng& g) {
            const quat<T> a = general_q<T>(g, 2), b = general_q<T>(g, 2);
            return err(left_divide(a, b), inverse(widen<R>(a)) * widen<R>(b));
        });
        run("dot", "general", [](rng& g) {
            const quat<T> a = general_q<T>(g, 2), b = general_q<T>(g, 2);
            return err(dot(a, b), dot(widen<R>(a), widen<R>(b)), length(widen<R>(a)) * length(widen<R>(b)));
        });
        run("length", "unit", [](rng& g) {
            const quat<T> a = unit_q<T>(g);
            return err(length(a), length(widen<R>(a)), length(widen<R>(a)));
        });
        run("length", "general", [](rng& g) {
            const quat<T> a = general_q<T>(g, 1);
            return err(length(a), length(widen<R>(a)), length(widen<R>(a)));
        });
        run("normalize", "unit", [](rng& g) {
            const quat<T> a = unit_q<T>(g);
            return err(normalize(a), normalize(widen<R>(a)));
        });
        run("normalize", "general", [](rng& g) {
            const quat<T> a = general_q<T>(g, 1);
            return err(normalize(a), normalize(widen<R>(a)));
        });
        run("inverse", "general", [](rng& g) {
            const quat<T> a = general_q<T>(g, 1);
            return err(inverse(a), inverse(widen<R>(a)));
        });
    }

    void functions() {
        run("exp", "unit", [](rng& g) {
            const quat<T> a = unit_q<T>(g);
            return err(exp(a), exp(widen<R>(a)));
        });
        run("exp", "moderate", [](rng& g) {
            const quat<T> a = moderate_q<T>(g);
            return err(exp(a), exp(widen<R>(a)));
        });
        run("exp", "tiny angle", [](rng& g) {
            const vec3<T> v(random_axis<T>(g) * tiny_angle(g));
            const quat<T> a{v, static_cast<T>(uniform(g, -1, 1))};
            return err(exp(a), exp(widen<R>(a)));
        });
        run("exp", "near pi", [](rng& g) {
            const vec3<T> v(random_axis<T>(g) * near_pi_angle(g));
            const quat<T> a{v, static_cast<T>(uniform(g, -1, 1))};
            return err(exp(a), exp(widen<R>(a)));
        });
        over("log", {{"unit", gen_unit}, {"general", gen_general}, {"tiny angle", gen_tiny}, {"near pi", gen_near_pi},
                     {"near -real", gen_near_negreal}},
             [](const quat<T>& q) { return log(q); }, [](const rq<R>& q) { return log(q); });
        auto pow_case = [](auto gen) {
            return [gen](rng& g) {
                const quat<T> a = gen(g);
                const T t = static_cast<T>(uniform(g, -3, 3));
                return err(pow(a, t), pow(widen<R>(a), R(t)));
            };
        };
        run("pow", "unit", pow_case([](rng& g) { return unit_q<T>(g); }));
        run("pow", "moderate", pow_case([](rng& g) { return moderate_q<T>(g); }));
        run("pow", "tiny angle", pow_case([](rng& g) { return rotation_by<T>(g, tiny_angle(g)); }));
        run("pow", "near -real", pow_case([](rng& g) { return near_negreal_q<T>(g); }));
        over("sqrt", {{"unit", gen_unit}, {"general", gen_general}, {"near -real", gen_near_negreal}},
             [](const quat<T>& q) { return sqrt(q); }, [](const rq<R>& q) { return sqrt(q); });
    }

    void vectors() {
        run("vec3 cross", "general", [](rng& g) {
            const vec3<T> a = general_v<T>(g, 2), b = general_v<T>(g, 2);
            return err(cross(a, b), cross(widen<R>(a), widen<R>(b)), length(widen<R>(a)) * length(widen<R>(b)));
        });
        run("vec3 dot", "general", [](rng& g) {
            const vec3<T> a = general_v<T>(g, 2), b = general_v<T>(g, 2);
            return err(dot(a, b), dot(widen<R>(a), widen<R>(b)), length(widen<R>(a)) * length(widen<R>(b)));
        });
        run("vec3 length", "general", [](rng& g) {
            const vec3<T> a = general_v<T>(g, 1);
            return err(length(a), length(widen<R>(a)), length(widen<R>(a)));
        });
        run("vec3 normalize", "general", [](rng& g) {
            const vec3<T> a = general_v<T>(g, 1);
            const rv<R> w = widen<R>(a);
            return err(normalize(a), w * (R(1) / length(w)));
        });
    }

    void rotations() {
        run("from_axis_angle", "general", [](rng& g) {
            const vec3<T> axis = general_v<T>(g, 1);
            const T angle = static_cast<T>(uniform(g, -2 * hamilton::pi<long double>, 2 * hamilton::pi<long double>));
            return err(from_axis_angle(axis, angle), from_axis_angle(widen<R>(axis), R(angle)));
        });
        run("from_axis_angle", "tiny angle", [](rng& g) {
            const vec3<T> axis = vec3<T>(random_axis<T>(g));
            const T angle = static_cast<T>(tiny_angle(g));
            return err(from_axis_angle(axis, angle), from_axis_angle(widen<R>(axis), R(angle)));
        });
        run("from_axis_angle", "near pi", [](rng& g) {
            const vec3<T> axis = vec3<T>(random_axis<T>(g));
            const T angle = static_cast<T>(near_pi_angle(g));
            return err(from_axis_angle(axis, angle), from_axis_angle(widen<R>(axis), R(angle)));
        });
        auto rotate_case = [](auto gen) {
            return [gen](rng& g) {
                const quat<T> q = gen(g);
                const vec3<T> v = random_vec<T>(g);
                return err(rotate(q, v), rotate(widen<R>(q), widen<R>(v)), length(widen<R>(v)));
            };
        };
        run("rotate", "unit", rotate_case([](rng& g) { return unit_q<T>(g); }));
        run("rotate", "tiny angle", rotate_case([](rng& g) { return rotation_by<T>(g, tiny_angle(g)); }));
        run("rotate", "near pi", rotate_case([](rng& g) { return rotation_by<T>(g, near_pi_angle(g)); }));
        run("rotate (length kept)", "unit", [](rng& g) {
            const quat<T> q = unit_q<T>(g);
            const vec3<T> v = random_vec<T>(g);
            const R n = length(widen<R>(v));
            return err(static_cast<T>(0), length(widen<R>(rotate(q, v))) - n, n);
        });
        run("rotate_sandwich", "general", [](rng& g) {
            const quat<T> q = general_q<T>(g, 1);
            const vec3<T> v = random_vec<T>(g);
            return err(rotate_sandwich(q, v), rotate(widen<R>(q), widen<R>(v)), length(widen<R>(v)));
        });
        run("rotate_about", "unit", [](rng& g) {
            const quat<T> q = unit_q<T>(g);
            const vec3<T> p = random_vec<T>(g), c = random_vec<T>(g);
            const rv<R> d = widen<R>(p) - widen<R>(c);
            return err(rotate_about(q, c, p), widen<R>(c) + rotate(widen<R>(q), d),
                       length(widen<R>(c)) + length(d));
        });
        over("to_mat3", {{"unit", gen_unit}, {"general", gen_general}, {"tiny angle", gen_tiny}, {"near pi", gen_near_pi}},
             [](const quat<T>& q) { return to_mat3(q); }, [](const rq<R>& q) { return to_mat3(q); });
        run("to_mat3 * v", "unit", [](rng& g) {
            const quat<T> q = unit_q<T>(g);
            const vec3<T> v = random_vec<T>(g);
            return err(to_mat3(q) * v, rotate(widen<R>(q), widen<R>(v)), length(widen<R>(v)));
        });
        run("transform_point", "unit", [](rng& g) {
            const quat<T> q = unit_q<T>(g);
            const vec3<T> v = random_vec<T>(g), t = random_vec<T>(g);
            const rv<R> want = rotate(widen<R>(q), widen<R>(v)) + widen<R>(t);
            return err(transform_point(to_mat4(q, t), v), want, length(widen<R>(v)) + length(widen<R>(t)));
        });
        run("determinant(to_mat3)", "unit", [](rng& g) {
            const quat<T> q = unit_q<T>(g);
            return err(determinant(to_mat3(q)), R(1), R(1));
        });
    }

    /// A matrix of R rounded to T entry by entry.
    static mat3<T> rounded(const rm3<R>& m) {
        mat3<T> mt;
        for (std::size_t c = 0; c < 3; ++c) {
            mt(0, c) = static_cast<T>(m.c[c].x);
            mt(1, c) = static_cast<T>(m.c[c].y);
            mt(2, c) = static_cast<T>(m.c[c].z);
        }
        return mt;
    }

    /// The error of got against want where q and -q are the same answer.
    static double err_either_sign(const quat<T>& got, const rq<R>& want) {
        return std::min(err(got, want), err(got, want * R(-1)));
    }

    void rotation_queries() {
        auto axis_angle_cases = [&](const char* domain, auto gen) {
            run("to_axis_angle: angle", domain, [gen](rng& g) {
                const quat<T> q = gen(g);
                const rq<R> w = widen<R>(q);
                const R s = length(vector(w));
                const R angle = R(2) * r_atan2(s, r_abs(w.w));
                return err(to_axis_angle(q).angle, angle, angle);
            });
            run("to_axis_angle: axis", domain, [gen](rng& g) {
                const quat<T> q = gen(g);
                const rq<R> w = widen<R>(q);
                const rv<R> v = vector(w) * ((w.w < R(0) ? R(-1) : R(1)) / length(vector(w)));
                return err(to_axis_angle(q).axis, v);
            });
        };
        axis_angle_cases("unit", [](rng& g) { return unit_q<T>(g); });
        axis_angle_cases("tiny angle", [](rng& g) { return rotation_by<T>(g, tiny_angle(g)); });
        axis_angle_cases("near pi", [](rng& g) { return rotation_by<T>(g, near_pi_angle(g)); });

        // from_mat3 of a rotation matrix rounded to T, against the rotation it was rounded from.
        auto mat_cases = [&](const char* domain, auto gen) {
            run("from_mat3", domain, [gen](rng& g) {
                const rq<R> q = normalize(widen<R>(gen(g)));
                return err_either_sign(from_mat3(rounded(to_mat3(q))), q);
            });
        };
        mat_cases("unit", [](rng& g) { return unit_q<T>(g); });
        mat_cases("tiny angle", [](rng& g) { return rotation_by<T>(g, tiny_angle(g)); });
        mat_cases("near pi", [](rng& g) { return rotation_by<T>(g, near_pi_angle(g)); });

        // from_to: the quaternion against the reference where that is well conditioned, and the
        // documented property rotate(from_to(u, v), û) == v̂ everywhere, antiparallel included.
        auto u_gen = [](rng& g) { return vec3<T>(random_axis<T>(g) * pow10(uniform(g, -3, 3))); };
        auto near_parallel = [u_gen](rng& g) {
            const vec3<T> u = u_gen(g);
            const vec3<long double> r = rotate(from_axis_angle(random_axis<T>(g), tiny_angle(g)), vec3<long double>(u));
            return std::pair<vec3<T>, vec3<T>>{u, vec3<T>(r * pow10(uniform(g, -3, 3)))};
        };
        auto near_opposite = [near_parallel](rng& g) {
            const auto p = near_parallel(g);
            return std::pair<vec3<T>, vec3<T>>{p.first, -p.second};
        };
        auto random_pair = [u_gen](rng& g) { return std::pair<vec3<T>, vec3<T>>{u_gen(g), u_gen(g)}; };
        // For the quaternion itself, pairs at most 120 degrees apart: towards antiparallel its axis
        // u × v is ill-conditioned (any perpendicular axis is right at exactly antiparallel), so
        // there only the mapping is a meaningful measure.
        auto random_pair_120 = [u_gen](rng& g) {
            std::pair<vec3<T>, vec3<T>> p;
            do p = {u_gen(g), u_gen(g)};
            while (dot(normalize(p.first), normalize(p.second)) < T(-0.5));
            return p;
        };
        auto from_to_q = [](auto gen) {
            return [gen](rng& g) {
                const auto p = gen(g);
                return err(from_to(p.first, p.second), from_to(widen<R>(p.first), widen<R>(p.second)));
            };
        };
        auto from_to_map = [](auto gen) {
            return [gen](rng& g) {
                const auto p = gen(g);
                const rv<R> u = widen<R>(p.first), v = widen<R>(p.second);
                const rv<R> mapped = rotate(widen<R>(from_to(p.first, p.second)), u * (R(1) / length(u)));
                return err(vec3<T>(T(0), T(0), T(0)), mapped - v * (R(1) / length(v)), R(1));
            };
        };
        run("from_to", "unit, <= 120 deg", from_to_q(random_pair_120));
        run("from_to", "near parallel", from_to_q(near_parallel));
        run("from_to (maps u to v)", "unit", from_to_map(random_pair));
        run("from_to (maps u to v)", "near parallel", from_to_map(near_parallel));
        run("from_to (maps u to v)", "near opposite", from_to_map(near_opposite));

        auto angle_case = [](auto gen_b) {
            return [gen_b](rng& g) {
                const quat<T> a = unit_q<T>(g);
                const quat<T> b = gen_b(g, a);
                // In absolute radians (eps_T rad): a unit quaternion rounded to T is off the unit
                // sphere by up to an ulp, which moves the angle between two of them by that much
                // in absolute terms, so a relative measure of a tiny angle would be ill-posed.
                const R want = angle_between(widen<R>(a), widen<R>(b));
                return err(angle_between(a, b), want, R(1));
            };
        };
        run("angle_between", "unit", angle_case([](rng& g, const quat<T>&) { return unit_q<T>(g); }), "eps rad");
        run("angle_between", "tiny angle", angle_case([](rng& g, const quat<T>& a) {
                return quat<T>(quat<long double>(a) * from_axis_angle(random_axis<T>(g), tiny_angle(g)));
            }), "eps rad");
        run("angle_between", "near pi", angle_case([](rng& g, const quat<T>& a) {
                return quat<T>(quat<long double>(a) * from_axis_angle(random_axis<T>(g), near_pi_angle(g)));
            }), "eps rad");
        run("angle_between", "near -q", angle_case([](rng& g, const quat<T>& a) {
                return quat<T>(-(quat<long double>(a) * from_axis_angle(random_axis<T>(g), tiny_angle(g))));
            }), "eps rad");

        run("swing_twist (swing * twist)", "unit", [](rng& g) {
            const quat<T> q = unit_q<T>(g);
            const vec3<T> axis = vec3<T>(random_axis<T>(g));
            const swing_twist_parts<T> p = swing_twist(q, axis);
            return err(p.swing * p.twist, widen<R>(q));
        });
    }

    void interpolation() {
        auto pair_case = [](auto gen_b, auto f, auto ref) {
            return [gen_b, f, ref](rng& g) {
                const quat<T> a = unit_q<T>(g);
                const quat<T> b = gen_b(g, a);
                const T t = static_cast<T>(uniform(g, 0, 1));
                return err(f(a, b, t), ref(widen<R>(a), widen<R>(b), R(t)));
            };
        };
        auto any_b = [](rng& g, const quat<T>&) { return unit_q<T>(g); };
        auto near_equal = [](rng& g, const quat<T>& a) {
            return quat<T>(quat<long double>(a) * from_axis_angle(random_axis<T>(g), tiny_angle(g)));
        };
        auto near_opposite = [near_equal](rng& g, const quat<T>& a) { return -near_equal(g, a); };
        auto slerp_t = [](const quat<T>& a, const quat<T>& b, T t) { return slerp(a, b, t); };
        auto slerp_r = [](const rq<R>& a, const rq<R>& b, R t) { return slerp(a, b, t, true); };
        auto no_flip_t = [](const quat<T>& a, const quat<T>& b, T t) { return slerp_no_flip(a, b, t); };
        auto no_flip_r = [](const rq<R>& a, const rq<R>& b, R t) { return slerp(a, b, t, false); };
        auto nlerp_t = [](const quat<T>& a, const quat<T>& b, T t) { return nlerp(a, b, t); };
        auto nlerp_r = [](rq<R> a, rq<R> b, R t) {
            if (dot(a, b) < R(0)) b = b * R(-1);
            return normalize(a * (R(1) - t) + b * t);
        };
        run("slerp", "unit", pair_case(any_b, slerp_t, slerp_r));
        run("slerp", "near equal", pair_case(near_equal, slerp_t, slerp_r));
        run("slerp", "near opposite", pair_case(near_opposite, slerp_t, slerp_r));
        run("slerp_no_flip", "unit", pair_case(any_b, no_flip_t, no_flip_r));
        run("slerp_no_flip", "near equal", pair_case(near_equal, no_flip_t, no_flip_r));
        run("nlerp", "unit", pair_case(any_b, nlerp_t, nlerp_r));
        run("nlerp", "near opposite", pair_case(near_opposite, nlerp_t, nlerp_r));
        run("integrate_world_angular_velocity", "unit", [](rng& g) {
            const quat<T> q = unit_q<T>(g);
            const vec3<T> omega = random_vec<T>(g, 10);
            const T dt = T(1) / T(60);
            const rv<R> w = widen<R>(omega);
            const rq<R> step = from_axis_angle(w, length(w) * R(dt));
            return err(integrate_world_angular_velocity(q, omega, dt), normalize(step * widen<R>(q)));
        });
    }

    void euler() {
        // Orders cycle through all 12 sequences and both frames, sample by sample.
        static constexpr int axes[12][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0},
                                            {0, 1, 0}, {0, 2, 0}, {1, 0, 1}, {1, 2, 1}, {2, 0, 2}, {2, 1, 2}};
        auto ref_from_euler = [](const euler_angles<T>& a, int order, bool intrinsic) {
            const rq<R> q0 = axis_rotation(axes[order][0], R(a.a0)), q1 = axis_rotation(axes[order][1], R(a.a1)),
                        q2 = axis_rotation(axes[order][2], R(a.a2));
            return intrinsic ? q0 * (q1 * q2) : q2 * (q1 * q0);
        };
        auto random_angles = [](rng& g) {
            const long double p = hamilton::pi<long double>;
            return euler_angles<T>{static_cast<T>(uniform(g, -p, p)), static_cast<T>(uniform(g, -p, p)),
                                   static_cast<T>(uniform(g, -p, p))};
        };
        // Near gimbal lock: the middle angle 10^u (u in [-10, -3]) rad from its lock value.
        auto gimbal_angles = [](rng& g, int order) {
            const long double p = hamilton::pi<long double>;
            const long double d = pow10(uniform(g, -10, -3));
            const bool proper = order >= 6;
            const long double lock = proper ? (g() & 1 ? 0 : p) : (g() & 1 ? p / 2 : -p / 2);
            const long double a1 = lock + (lock > 0 ? -d : d);
            return euler_angles<T>{static_cast<T>(uniform(g, -p, p)), static_cast<T>(a1),
                                   static_cast<T>(uniform(g, -p, p))};
        };
        long k = 0;
        auto next = [&k]() { return k++; };
        run("from_euler", "unit", [&](rng& g) {
            const long i = next();
            const int order = static_cast<int>(i % 12);
            const bool intrinsic = (i / 12) % 2 == 0;
            const euler_angles<T> a = random_angles(g);
            return err(from_euler(a, static_cast<euler_order>(order), intrinsic ? euler_frame::intrinsic : euler_frame::extrinsic),
                       ref_from_euler(a, order, intrinsic));
        });
        auto round_trip = [&](bool gimbal) {
            return [&, gimbal](rng& g) {
                const long i = next();
                const int order = static_cast<int>(i % 12);
                const bool intrinsic = (i / 12) % 2 == 0;
                const euler_frame frame = intrinsic ? euler_frame::intrinsic : euler_frame::extrinsic;
                quat<T> q;
                if (gimbal) {
                    const euler_angles<T> a = gimbal_angles(g, order);
                    q = quat<T>(from_euler(euler_angles<long double>{a.a0, a.a1, a.a2}, static_cast<euler_order>(order), frame));
                } else {
                    q = unit_q<T>(g);
                }
                const euler_result<T> r = to_euler(q, static_cast<euler_order>(order), frame);
                const rq<R> rebuilt = ref_from_euler(r.angles, order, intrinsic), want = normalize(widen<R>(q));
                return std::min(ulps_q(rebuilt, want), ulps_q(rebuilt, want * R(-1)));
            };
        };
        run("from_euler(to_euler(q))", "unit", round_trip(false));
        run("from_euler(to_euler(q))", "near gimbal lock", round_trip(true));
        // The middle angle of intrinsic xyz near lock, against atan2(m02, hypot(m00, m01)) in R.
        run("to_euler: middle angle", "near gimbal lock", [&](rng& g) {
            const euler_angles<T> a = gimbal_angles(g, 0);
            const quat<T> q(from_euler(euler_angles<long double>{a.a0, a.a1, a.a2}, euler_order::xyz, euler_frame::intrinsic));
            const rm3<R> m = to_mat3(widen<R>(q));
            // m(0, 2) = sin a1, and m(0, 0), m(0, 1) carry cos a1.
            const R s = m.c[2].x, c = r_sqrt(m.c[0].x * m.c[0].x + m.c[1].x * m.c[1].x);
            const R want = r_atan2(s, c);
            return err(to_euler(q, euler_order::xyz, euler_frame::intrinsic).angles.a1, want, r_abs(want));
        });
    }

    /// The error in ulps of T of a quaternion computed in R.
    static double ulps_q(const rq<R>& got, const rq<R>& want) {
        return ulps_of<T>(max_abs(got - want), length(want));
    }

    void batch() {
        run("batch rotate (AoS, 64 points)", "unit", [](rng& g) {
            const quat<T> q = unit_q<T>(g);
            vec3<T> in[64], out[64];
            for (vec3<T>& v : in) v = random_vec<T>(g);
            rotate(q, in, out, 64);
            double e = 0;
            for (int i = 0; i < 64; ++i)
                e = std::max(e, err(out[i], rotate(widen<R>(q), widen<R>(in[i])), length(widen<R>(in[i]))));
            return e;
        });
    }

    // Dual quaternions: the dual part's error in ulps of |real| + |dual| (it is a translation, whose
    // rounding is set by the rotation's as much as by its own size).
    static dualquat<T> rigid(rng& g) { return from_rotation_translation(unit_q<T>(g), random_vec<T>(g, 10)); }
    static double err_dq(const dualquat<T>& got, const rdq<R>& want) {
        const R m = length(want.r) + length(want.d);
        return std::max(err(got.real, want.r, m), err(got.dual, want.d, m));
    }
    void dual_quaternions() {
        run("dualquat a * b", "rigid", [](rng& g) {
            const dualquat<T> a = rigid(g), b = rigid(g);
            return err_dq(a * b, widen<R>(a) * widen<R>(b));
        });
        run("dualquat transform_point", "rigid", [](rng& g) {
            const dualquat<T> a = rigid(g);
            const vec3<T> p = random_vec<T>(g);
            const rv<R> t = translation(widen<R>(a));
            return err(transform_point(a, p), transform_point(widen<R>(a), widen<R>(p)), length(widen<R>(p)) + length(t));
        });
        run("dualquat translation", "rigid", [](rng& g) {
            const dualquat<T> a = rigid(g);
            return err(translation(a), translation(widen<R>(a)));
        });
        run("dualquat normalize", "non-unit", [](rng& g) {
            const dualquat<T> a = rigid(g);
            const T k = static_cast<T>(pow10(uniform(g, -3, 3))), along = static_cast<T>(uniform(g, -1, 1)) * k;
            const dualquat<T> bad{a.real * k, a.dual * k + a.real * along};
            return err_dq(normalize(bad), normalize(widen<R>(bad)));
        });
        run("dualquat to_mat4", "rigid", [](rng& g) {
            const dualquat<T> a = rigid(g);
            const mat4<T> m = to_mat4(a);
            const rv<R> t = translation(widen<R>(a));
            return std::max(err(m.linear(), to_mat3(widen<R>(a.real))), err(m.translation(), t, length(t) + R(1)));
        });
        run("dualquat from_mat4", "rigid", [](rng& g) {
            // A rigid matrix rounded to T from R, against the motion it was rounded from.
            const rq<R> q = normalize(widen<R>(unit_q<long double>(g)));
            const vec3<T> t = random_vec<T>(g, 10);
            const dualquat<T> d = from_mat4(mat4<T>(rounded(to_mat3(q)), t));
            return std::max(err_either_sign(d.real, q), err(translation(d), widen<R>(t), length(widen<R>(t)) + R(1)));
        });
        run("dualquat to_screw: angle", "rigid", [](rng& g) {
            const dualquat<T> a = rigid(g);
            const rq<R> r = widen<R>(a.real);
            const R angle = R(2) * r_atan2(length(vector(r)), r_abs(r.w));
            return err(to_screw(a).angle, angle, angle);
        });
        run("dualquat to_screw: pitch", "rigid", [](rng& g) {
            const dualquat<T> a = rigid(g);
            const rq<R> r = widen<R>(a.real);
            const rv<R> l = vector(r) * ((r.w < R(0) ? R(-1) : R(1)) / length(vector(r)));
            const rv<R> t = translation(widen<R>(a));
            return err(to_screw(a).pitch, dot(t, l), length(t));
        });
        auto sclerp_case = [](auto gen_delta) {
            return [gen_delta](rng& g) {
                const dualquat<T> a = rigid(g);
                const dualquat<T> b = a * gen_delta(g);
                const T t = static_cast<T>(uniform(g, 0, 1));
                // The shortest path negates b when a.real · b.real < 0. Within rounding of a half
                // turn the two paths are equally short and that sign is decided by rounding; the
                // reference takes the path the function took (the decision as computed in T).
                const T d = dot(normalize(a).real, normalize(b).real);
                const bool negate_b = d < T(0);
                const dualquat<T> got = sclerp(a, b, t);
                const auto e = err_dq(got, sclerp(widen<R>(a), widen<R>(b), R(t), negate_b));
                // Fast math reassociates that dot product differently in sclerp and here, and FMA
                // contraction may fuse it (or the products b is normalized with) differently in the
                // two inlining contexts (clang native, float: d = 0 here, < 0 in sclerp), so within a
                // few roundings of zero the function may have taken the other path: either one counts.
                if ((build_fast_math || build_fma) && std::fabs(d) <= T(64) * std::numeric_limits<T>::epsilon())
                    return std::min(e, err_dq(got, sclerp(widen<R>(a), widen<R>(b), R(t), !negate_b)));
                return e;
            };
        };
        auto screw_by = [](rng& g, long double angle) {
            const vec3<T> axis(random_axis<T>(g));
            const vec3<T> c = random_vec<T>(g, 5);
            return from_screw(screw<T>{axis, static_cast<T>(angle), static_cast<T>(uniform(g, -5, 5)), cross(c, axis)});
        };
        run("dualquat sclerp", "rigid", sclerp_case([](rng& g) { return rigid(g); }));
        run("dualquat sclerp", "tiny angle", sclerp_case([screw_by](rng& g) { return screw_by(g, tiny_angle(g)); }));
        run("dualquat sclerp", "near pi", sclerp_case([screw_by](rng& g) { return screw_by(g, near_pi_angle(g)); }));
        run("dualquat sclerp", "pure translation",
            sclerp_case([](rng& g) { return from_translation(random_vec<T>(g, 10)); }));
        run("dualquat blend (skin_points, 4 bones)", "rigid", [](rng& g) {
            const dualquat<T> palette[4] = {rigid(g), rigid(g), rigid(g), rigid(g)};
            bone_influence<T> v;
            T sum(0);
            for (std::uint32_t k = 0; k < 4; ++k) {
                v.bone[k] = k;
                v.weight[k] = static_cast<T>(uniform(g, 0, 1));
                sum += v.weight[k];
            }
            const vec3<T> p = random_vec<T>(g);
            vec3<T> out;
            skin_points(palette, 4, &v, &p, &out, 1);
            rdq<R> acc{rq<R>{R(0), R(0), R(0), R(0)}, rq<R>{R(0), R(0), R(0), R(0)}};
            const rdq<R> first = widen<R>(palette[0]);
            for (int k = 0; k < 4; ++k) {
                const rdq<R> b = widen<R>(palette[k]);
                const R w = R(v.weight[k]) * (dot(first.r, b.r) < R(0) ? R(-1) : R(1));
                acc = {acc.r + b.r * w, acc.d + b.d * w};
            }
            const rdq<R> n = normalize(acc);
            return err(out, transform_point(n, widen<R>(p)), length(widen<R>(p)) + length(translation(n)));
        });
    }

    void motion_estimation() {
        auto rv_cases = [&](const char* domain, auto angle_of) {
            run("from_rotation_vector", domain, [angle_of](rng& g) {
                const vec3<T> v(random_axis<T>(g) * angle_of(g));
                return err(from_rotation_vector(v), from_rotation_vector(widen<R>(v)));
            });
            run("to_rotation_vector", domain, [angle_of](rng& g) {
                const quat<T> q = rotation_by<T>(g, angle_of(g));
                const quat<T> s = g() & 1 ? -q : q;
                return err(to_rotation_vector(s), to_rotation_vector(widen<R>(s)));
            });
        };
        rv_cases("angle in [0, pi]", [](rng& g) { return uniform(g, 0, detail::pi<long double>); });
        rv_cases("tiny angle", [](rng& g) { return tiny_angle(g); });
        rv_cases("near pi", [](rng& g) { return near_pi_angle(g); });
        // Angular velocities: error in ulps of |ω| (the relative rotation is at least 0.1 rad).
        auto velocity_case = [](bool world) {
            return [world](rng& g) {
                const quat<T> q0 = unit_q<T>(g);
                const quat<T> q1(quat<long double>(q0) * from_axis_angle(random_axis<T>(g), uniform(g, 0.1L, 3.1L)));
                const T dt = T(1) / T(60);
                const rq<R> a = widen<R>(q0), b = widen<R>(q1);
                const rv<R> want = to_rotation_vector(world ? b * conjugate(a) : conjugate(a) * b) * (R(1) / R(dt));
                return err(world ? world_angular_velocity(q0, q1, dt) : local_angular_velocity(q0, q1, dt), want);
            };
        };
        run("world_angular_velocity", "0.1 to 3.1 rad apart", velocity_case(true));
        run("local_angular_velocity", "0.1 to 3.1 rad apart", velocity_case(false));
        run("rotate_towards", "unit", [](rng& g) {
            const quat<T> a = unit_q<T>(g), b = unit_q<T>(g);
            const T step = static_cast<T>(uniform(g, 0, 1)) * angle_between(a, b);
            const rq<R> wa = widen<R>(a), wb = widen<R>(b);
            return err(rotate_towards(a, b, step), slerp(wa, wb, R(step) / angle_between(wa, wb), true));
        });
        if constexpr (!std::is_same_v<T, long double>) {
            // The spline evaluated in long double by the same templates: rounding only (R = long double).
            run("rotation_spline", "uneven keys", [](rng& g) {
                quat<T> keys[4];
                T times[4];
                quat<long double> lkeys[4];
                long double ltimes[4];
                long double t = 0;
                for (int i = 0; i < 4; ++i) {
                    keys[i] = i == 0 ? unit_q<T>(g) : quat<T>(quat<long double>(keys[i - 1]) *
                                                              from_axis_angle(random_axis<T>(g), uniform(g, 0, 1.5L)));
                    times[i] = static_cast<T>(t);
                    lkeys[i] = quat<long double>(keys[i]);
                    ltimes[i] = times[i];
                    t += uniform(g, 0.05L, 2);
                }
                const T at = static_cast<T>(uniform(g, ltimes[1], ltimes[2]));
                const quat<long double> want = rotation_spline(lkeys, ltimes, 4, static_cast<long double>(at));
                return err(rotation_spline(keys, times, 4, at), widen<R>(want));
            });
        }
        run("average_rotation", "clustered", [](rng& g) {
            const quat<long double> centre = unit_q<long double>(g);
            const std::size_t n = 3 + static_cast<std::size_t>(g() % 38);
            quat<T> qs[40];
            T w[40];
            R m[4][4] = {};
            for (std::size_t i = 0; i < n; ++i) {
                const vec3<long double> v{uniform(g, -0.3L, 0.3L), uniform(g, -0.3L, 0.3L), uniform(g, -0.3L, 0.3L)};
                qs[i] = quat<T>(centre * from_axis_angle(v, length(v)) * (g() & 1 ? -1.0L : 1.0L));
                w[i] = static_cast<T>(uniform(g, 0.1L, 2));
                const R c[4] = {R(qs[i].w), R(qs[i].x), R(qs[i].y), R(qs[i].z)};
                for (int r = 0; r < 4; ++r)
                    for (int k = 0; k < 4; ++k) m[r][k] += R(w[i]) * c[r] * c[k];
            }
            const quat<T> got = average_rotation(qs, w, n);
            return err_either_sign(got, dominant_eigenvector(m, widen<R>(got)));
        });
        auto align_case = [](bool rssd) {
            return [rssd](rng& g) {
                const rq<R> truth = widen<R>(quat<long double>(unit_q<long double>(g)));
                const std::size_t n = 3 + static_cast<std::size_t>(g() % 38);
                vec3<T> a[40], b[40];
                R s[3][3] = {};
                for (std::size_t i = 0; i < n; ++i) {
                    b[i] = random_vec<T>(g, 2);
                    const rv<R> rb = rotate(truth, widen<R>(b[i]));
                    a[i] = vec3<T>(static_cast<T>(static_cast<long double>(rb.x) + uniform(g, -0.05L, 0.05L)),
                                   static_cast<T>(static_cast<long double>(rb.y) + uniform(g, -0.05L, 0.05L)),
                                   static_cast<T>(static_cast<long double>(rb.z) + uniform(g, -0.05L, 0.05L)));
                    const R bv[3] = {R(b[i].x), R(b[i].y), R(b[i].z)}, av[3] = {R(a[i].x), R(a[i].y), R(a[i].z)};
                    for (int p = 0; p < 3; ++p)
                        for (int q = 0; q < 3; ++q) s[p][q] += bv[p] * av[q];
                }
                const R m[4][4] = {{s[0][0] + s[1][1] + s[2][2], s[1][2] - s[2][1], s[2][0] - s[0][2], s[0][1] - s[1][0]},
                                   {s[1][2] - s[2][1], s[0][0] - s[1][1] - s[2][2], s[0][1] + s[1][0], s[2][0] + s[0][2]},
                                   {s[2][0] - s[0][2], s[0][1] + s[1][0], s[1][1] - s[0][0] - s[2][2], s[1][2] + s[2][1]},
                                   {s[0][1] - s[1][0], s[2][0] + s[0][2], s[1][2] + s[2][1], s[2][2] - s[0][0] - s[1][1]}};
                const alignment<T> got = align_vectors(a, b, nullptr, n);
                const rq<R> want = dominant_eigenvector(m, widen<R>(got.rotation));
                if (!rssd) return err_either_sign(got.rotation, want);
                R sum(0);
                for (std::size_t i = 0; i < n; ++i) {
                    const rv<R> d = widen<R>(a[i]) - rotate(want, widen<R>(b[i]));
                    sum += dot(d, d);
                }
                // In ulps of the data's size sqrt(Σ |aᵢ|²): the residuals aᵢ - R bᵢ are differences of
                // terms that large, so that is the scale their rounding has.
                R size(0);
                for (std::size_t i = 0; i < n; ++i) size += dot(widen<R>(a[i]), widen<R>(a[i]));
                return err(got.rssd, r_sqrt(sum), r_sqrt(size));
            };
        };
        run("align_vectors", "clustered", align_case(false));
        run("align_vectors: rssd", "clustered", align_case(true));
        // T R S composed in the reference type and rounded to T; scales 10^[-3, 3], any signs.
        auto trs_case = [](bool rotation) {
            return [rotation](rng& g) {
                const quat<T> r = unit_q<T>(g);
                R sc[3];
                for (R& c : sc) c = R(static_cast<T>(pow10(uniform(g, -3, 3)) * (g() & 1 ? 1 : -1)));
                const rm3<R> m = to_mat3(widen<R>(r));
                mat4<T> mt;
                for (std::size_t c = 0; c < 3; ++c) {
                    mt(0, c) = static_cast<T>(m.c[c].x * sc[c]);
                    mt(1, c) = static_cast<T>(m.c[c].y * sc[c]);
                    mt(2, c) = static_cast<T>(m.c[c].z * sc[c]);
                }
                const std::optional<trs<T>> d = try_decompose_trs(mt);
                if (!d) return std::numeric_limits<double>::infinity();
                const R sign = sc[0] * sc[1] * sc[2] < R(0) ? R(-1) : R(1);
                if (!rotation) {
                    // |scale| per axis, relative; the sign rule is checked by the tests.
                    double e = 0;
                    const T got[3] = {d->scale.x, d->scale.y, d->scale.z};
                    for (int c = 0; c < 3; ++c) e = std::max(e, err(std::fabs(got[c]), r_abs(sc[c]), r_abs(sc[c])));
                    return e;
                }
                // R' = R diag(sign of each scale) diag(det sign on x): the rotation of the normalized,
                // x-sign-corrected columns, built in R from the reference matrix.
                rm3<R> u;
                for (int c = 0; c < 3; ++c) {
                    const R f = (sc[c] < R(0) ? R(-1) : R(1)) * (c == 0 ? sign : R(1));
                    u.c[c] = m.c[c] * f;
                }
                // Compared as rotation matrices, in ulps of 1.
                const rm3<R> got_m = to_mat3(widen<R>(d->rotation));
                double e = 0;
                for (int c = 0; c < 3; ++c) e = std::max(e, err(vec3<T>(T(0), T(0), T(0)), got_m.c[c] - u.c[c], R(1)));
                return e;
            };
        };
        run("try_decompose_trs: rotation", "TRS", trs_case(true));
        run("try_decompose_trs: scale", "TRS", trs_case(false));
    }

    // Composing a million small rotations, q <- q * step, under three renormalization policies.
    // The policy the README recommends is normalize() after every composition; the others are
    // measured so users see what skipping it costs (the seeded run is deterministic).
    void drift() {
        const long steps = 1000000;
        // 4096 random steps by 1e-3 rad (unit quaternions rounded to T), applied in turn.
        std::vector<quat<T>> pool(4096);
        rng g(seed_of("drift", "1e6 steps", type_index<T>));
        for (quat<T>& p : pool) p = rotation_by<T>(g, 1e-3L);
        auto walk = [&](const char* name, long every) {
            if (!selected(opt, name)) return;
            quat<T> q{};
            R worst(0);
            for (long i = 1; i <= steps; ++i) {
                q = q * pool[static_cast<std::size_t>(i) & 4095];
                // | |q| - 1 | = | |q|² - 1 | / 2 to first order (exact to 1e-4 relative here),
                // measured before any renormalization: the worst |q| a caller can see.
                const rq<R> w = widen<R>(q);
                worst = r_max(worst, r_abs(dot(w, w) - R(1)));
                if (every > 0 && i % every == 0) q = normalize(q);
            }
            result& r = row(name, "1e6 steps", "ulps");
            r.max[type_index<T>] = err(static_cast<T>(0), worst / R(2), R(1));
        };
        walk("drift: normalize every step", 1);
        walk("drift: normalize every 1000", 1000);
        walk("drift: never normalize", 0);
    }
};

// ---------------------------------------------------------------------------------------------
const bound_row* find_bound(const result& r) {
    for (const build_bound_row& b : build_bounds)
        if (b.active && r.function == b.bound.function && r.domain == b.bound.domain) return &b.bound;
    for (const bound_row& b : bounds)
        if (r.function == b.function && r.domain == b.domain) return &b;
    return nullptr;
}

std::string fmt(double v) {
    char b[32];
    if (std::isinf(v)) return "inf";
    if (v == 0) return "0";
    std::snprintf(b, sizeof b, "%.3g", v);
    return b;
}

std::string report(const options& opt) {
    std::string s;
    char line[512];
    s += "| function | domain | unit | float | double | long double |\n";
    s += "|---|---|---|---|---|---|\n";
    for (const result& r : results) {
        const bound_row* b = find_bound(r);
        std::snprintf(line, sizeof line, "| `%s` | %s | %s |", r.function.c_str(), r.domain.c_str(), r.unit.c_str());
        s += line;
        const double bs[3] = {b ? b->f : -1, b ? b->d : -1, b ? b->l : -1};
        for (int t = 0; t < 3; ++t) {
            // Appended piece by piece: g++ 12 at -O3 reports a false -Wrestrict for
            // "literal" + std::string&& (GCC bug 105329).
            s += ' ';
            s += r.max[t] < 0 ? std::string("-") : fmt(r.max[t]);
            s += " (≤ ";
            s += b ? fmt(bs[t]) : std::string("?");
            s += ") |";
        }
        s += "\n";
    }
    s += "\nEach cell: the largest error measured (the bound CTest enforces, in parentheses). ulps: "
         "max component error / (eps_T |reference|); eps rad: absolute angle error / eps_T.\n";
    std::snprintf(line, sizeof line, "%ld samples per cell; reference: long double for float and double, %s for long double.\n",
                  opt.samples, wide_name);
    s += line;
    s += "\nDomains:\n\n";
    for (const auto& d : domain_legend) s += std::string("- **") + d[0] + "**: " + d[1] + "\n";
    return s;
}

int check(const options& opt) {
    int failures = 0;
    for (const result& r : results) {
        const bound_row* b = find_bound(r);
        for (int t = 0; t < 3; ++t) {
            if (r.max[t] < 0) continue;
            if (!b) {
                std::fprintf(stderr, "FAIL: no bound for %s / %s\n", r.function.c_str(), r.domain.c_str());
                ++failures;
                break;
            }
            const double bound = t == 0 ? b->f : t == 1 ? b->d : b->l;
            if (!(r.max[t] <= bound)) {
                std::fprintf(stderr, "FAIL: %s / %s / %s: measured %s > bound %s\n", r.function.c_str(),
                             r.domain.c_str(), type_names[t], fmt(r.max[t]).c_str(), fmt(bound).c_str());
                ++failures;
            }
        }
    }
    for (const bound_row& b : bounds) {
        if (!selected(opt, b.function)) continue;
        bool used = false;
        for (const result& r : results) used = used || (r.function == b.function && r.domain == b.domain);
        if (!used) {
            std::fprintf(stderr, "FAIL: bound %s / %s measures nothing\n", b.function, b.domain);
            ++failures;
        }
    }
    return failures;
}

}  // namespace
}  // namespace hamilton::accuracy

int main(int argc, char** argv) {
    using namespace hamilton::accuracy;
    options opt;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--full") == 0) {
            opt.full = true;
            opt.samples = 1000000;
        } else if (std::strcmp(argv[i], "--samples") == 0 && i + 1 < argc) {
            opt.samples = std::atol(argv[++i]);
        } else if (std::strcmp(argv[i], "--only") == 0 && i + 1 < argc) {
            opt.only = argv[++i];
        } else if (std::strcmp(argv[i], "--out") == 0 && i + 1 < argc) {
            opt.out = argv[++i];
        } else {
            std::fprintf(stderr, "usage: %s [--full] [--samples N] [--only NAME,NAME] [--out FILE]\n", argv[0]);
            return 2;
        }
    }
    runner<float>{opt}.all();
    runner<double>{opt}.all();
    runner<long double>{opt}.all();
    const std::string md = report(opt);
    std::fputs(md.c_str(), stdout);
    if (opt.out) {
        std::FILE* f = std::fopen(opt.out, "w");
        if (!f) {
            std::fprintf(stderr, "cannot write %s\n", opt.out);
            return 2;
        }
        std::fputs(md.c_str(), f);
        std::fclose(f);
    }
    const int failures = check(opt);
    if (failures) std::fprintf(stderr, "%d accuracy bound(s) exceeded\n", failures);
    return failures ? 1 : 0;
}
