// SPDX-License-Identifier: MIT
// Euler angles: all 24 conventions against per-axis products of from_axis_angle (long double) and
// glm::angleAxis, round trips both ways, gimbal lock, closest-to-reference extraction, GLM's
// eulerAngles/pitch/yaw/roll and gtx/euler_angles, and the engines' documented formulas.
#define GLM_ENABLE_EXPERIMENTAL
#include "support/support.hpp"

#include <hamilton/euler.hpp>

#include <glm/gtx/euler_angles.hpp>

#include <array>
#include <cmath>

using namespace hamilton;
using namespace hamilton::test;

namespace {

// Tolerances, in multiples of epsilon of the result's magnitude, stated once.
// from_euler: six libm sin/cos (about 1 ulp each) and two Hamilton products.
constexpr double from_euler_ulps = 4;
// from_euler(to_euler(q)) vs q: the locked branch may drop up to the lock threshold (4 eps) of q;
// otherwise a few atan2/hypot roundings plus from_euler.
constexpr double rebuild_ulps = 4 + 8;
// Angles: the outer angles of a decomposition have condition number ~ 1 / sin(d/2), d the middle
// angle's distance to lock, so their absolute error is allowed angle_ulps / sin(d/2) eps.
constexpr double angle_ulps = 4;

constexpr std::array<euler_order, 12> all_orders = {
    euler_order::xyz, euler_order::xzy, euler_order::yxz, euler_order::yzx, euler_order::zxy, euler_order::zyx,
    euler_order::xyx, euler_order::xzx, euler_order::yxy, euler_order::yzy, euler_order::zxz, euler_order::zyz};
constexpr std::array<euler_frame, 2> all_frames = {euler_frame::extrinsic, euler_frame::intrinsic};

const char* name(euler_order o) {
    static const char* const names[12] = {"xyz", "xzy", "yxz", "yzx", "zxy", "zyx",
                                          "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"};
    return names[static_cast<int>(o)];
}
const char* name(euler_frame f) { return f == euler_frame::extrinsic ? "extrinsic" : "intrinsic"; }

// The order's axes, spelled out independently of the header's table.
std::array<int, 3> letters(euler_order o) {
    const char* n = name(o);
    return {n[0] - 'x', n[1] - 'x', n[2] - 'x'};
}
template <class T>
vec3<T> unit_axis(int i) {
    return {T(i == 0), T(i == 1), T(i == 2)};
}

/// The reference: the product of one from_axis_angle per axis in long double, composed as the
/// definition says (extrinsic: the first rotation acts first, so it is rightmost).
template <class T>
quat<long double> reference_quat(const euler_angles<T>& a, euler_order o, euler_frame f) {
    const auto ax = letters(o);
    const quat<long double> q0 = from_axis_angle(unit_axis<long double>(ax[0]), (long double)a.a0);
    const quat<long double> q1 = from_axis_angle(unit_axis<long double>(ax[1]), (long double)a.a1);
    const quat<long double> q2 = from_axis_angle(unit_axis<long double>(ax[2]), (long double)a.a2);
    return f == euler_frame::extrinsic ? q2 * q1 * q0 : q0 * q1 * q2;
}

/// The same with glm::angleAxis in T.
template <class T>
glm::qua<T, glm::defaultp> glm_reference(const euler_angles<T>& a, euler_order o, euler_frame f) {
    const auto ax = letters(o);
    using gv = glm::vec<3, T, glm::defaultp>;
    const auto axis = [](int i) { return gv(T(i == 0), T(i == 1), T(i == 2)); };
    const auto q0 = glm::angleAxis(a.a0, axis(ax[0]));
    const auto q1 = glm::angleAxis(a.a1, axis(ax[1]));
    const auto q2 = glm::angleAxis(a.a2, axis(ax[2]));
    return f == euler_frame::extrinsic ? q2 * q1 * q0 : q0 * q1 * q2;
}

/// Error in ulps of two quaternions as rotations (q and -q are the same).
template <class T, class R>
double rotation_error_ulps(const quat<T>& got, const quat<R>& want) {
    return std::min(error_ulps(got, want), error_ulps(-got, want));
}

/// |x - y| reduced mod 2 pi, for angles that may sit on either side of the +-pi seam.
long double angle_distance(long double x, long double y) {
    return std::fabs(std::remainder(x - y, 2 * 3.141592653589793238462643383279502884L));
}

/// Absolute tolerance for the outer angles when the middle angle is at distance d from lock.
template <class T>
long double outer_tolerance(long double d) {
    return (long double)angle_ulps * (long double)eps<T> / std::sin(d / 2);
}

/// The distance of a middle angle (any value) to the nearest singular value: k pi for proper
/// orders, pi/2 + k pi for Tait-Bryan.
template <class T>
long double lock_distance(euler_order o, long double middle) {
    const long double pi = 3.141592653589793238462643383279502884L;
    return std::fabs(std::remainder(is_proper_euler(o) ? middle : middle - pi / 2, pi));
}

template <class T>
euler_angles<T> random_in_range(rng& g, euler_order o, long double margin) {
    const T pi = hamilton::pi<T>;
    const T lo = is_proper_euler(o) ? T(margin) : -pi / 2 + T(margin);
    const T hi = is_proper_euler(o) ? pi - T(margin) : pi / 2 - T(margin);
    return {uniform<T>(g, -pi * T(0.999), pi * T(0.999)), uniform<T>(g, lo, hi),
            uniform<T>(g, -pi * T(0.999), pi * T(0.999))};
}

template <class T>
bool in_ranges(const euler_angles<T>& a, euler_order o) {
    const T pi = hamilton::pi<T>;
    const bool outer = a.a0 > -pi && a.a0 <= pi && a.a2 > -pi && a.a2 <= pi;
    const bool middle = is_proper_euler(o) ? (a.a1 >= T(0) && a.a1 <= pi) : (a.a1 >= -pi / 2 && a.a1 <= pi / 2);
    return outer && middle;
}

template <class T>
long double distance2(const euler_angles<T>& a, const euler_angles<T>& r) {
    const long double d0 = (long double)a.a0 - r.a0, d1 = (long double)a.a1 - r.a1, d2 = (long double)a.a2 - r.a2;
    return d0 * d0 + d1 * d1 + d2 * d2;
}

}  // namespace

TEMPLATE_TEST_CASE("from_euler is the product of one axis rotation per angle in the stated order",
                   "[euler]", HAMILTON_ALL_REAL_TYPES) {
    using T = TestType;
    rng g(301);
    for (euler_order o : all_orders)
        for (euler_frame f : all_frames)
            for (int n = 0; n < 200; ++n) {
                const T span = T(2) * hamilton::pi<T>;
                const euler_angles<T> a{uniform<T>(g, -span, span), uniform<T>(g, -span, span), uniform<T>(g, -span, span)};
                const quat<T> q = from_euler(a, o, f);
                INFO(name(o) << " " << name(f) << " " << a.a0 << " " << a.a1 << " " << a.a2);
                CHECK(error_ulps(q, reference_quat(a, o, f)) <= from_euler_ulps);
                CHECK(rotation_error_ulps(q, ref(from_glm(glm_reference(a, o, f)))) <= 2 * from_euler_ulps);
            }
}

TEST_CASE("from_euler: hand-computed meanings of extrinsic and intrinsic", "[euler]") {
    const double h = 0.5 * 3.14159265358979323846;
    // Intrinsic xyz = qx qy qz; extrinsic xyz = qz qy qx (x acts first, about the fixed x).
    const quatd qx = from_axis_angle(vec3d{1, 0, 0}, 0.3), qy = from_axis_angle(vec3d{0, 1, 0}, h),
                qz = from_axis_angle(vec3d{0, 0, 1}, 0.5);
    CHECK(error_ulps(from_euler(euler_angles<double>{0.3, h, 0.5}, euler_order::xyz, euler_frame::intrinsic),
                     ref(qx * qy * qz)) <= from_euler_ulps);
    CHECK(error_ulps(from_euler(euler_angles<double>{0.3, h, 0.5}, euler_order::xyz, euler_frame::extrinsic),
                     ref(qz * qy * qx)) <= from_euler_ulps);
    // Extrinsic abc (a0, a1, a2) is intrinsic cba (a2, a1, a0).
    CHECK(from_euler(euler_angles<double>{0.1, 0.2, 0.3}, euler_order::zxy, euler_frame::extrinsic) ==
          from_euler(euler_angles<double>{0.3, 0.2, 0.1}, euler_order::yxz, euler_frame::intrinsic));
    // On points: 90 degrees about the fixed x, then 90 about the fixed y, takes y to z, then z to x.
    const quatd q = from_euler(euler_angles<double>{h, h, 0}, euler_order::xyz, euler_frame::extrinsic);
    const vec3d y_image = rotate(q, vec3d{0, 1, 0});
    CHECK(error_ulps(y_image, vec3<long double>{1, 0, 0}) <= from_euler_ulps);
}

TEMPLATE_TEST_CASE("to_euler inverts from_euler inside the ranges away from lock", "[euler]", HAMILTON_ALL_REAL_TYPES) {
    using T = TestType;
    rng g(302);
    for (euler_order o : all_orders)
        for (euler_frame f : all_frames)
            for (int n = 0; n < 300; ++n) {
                const euler_angles<T> a = random_in_range<T>(g, o, 0.01L);
                const euler_result<T> r = to_euler(from_euler(a, o, f), o, f);
                const long double d = lock_distance<T>(o, a.a1);
                INFO(name(o) << " " << name(f) << " in " << a.a0 << " " << a.a1 << " " << a.a2 << " out "
                             << r.angles.a0 << " " << r.angles.a1 << " " << r.angles.a2);
                CHECK_FALSE(r.gimbal_lock);
                CHECK(in_ranges(r.angles, o));
                CHECK(error_ulps(r.angles.a1, (long double)a.a1) * std::fabs((long double)a.a1) <=
                      angle_ulps * hamilton::pi<long double>);
                CHECK(angle_distance(r.angles.a0, a.a0) <= outer_tolerance<T>(d));
                CHECK(angle_distance(r.angles.a2, a.a2) <= outer_tolerance<T>(d));
            }
}

TEMPLATE_TEST_CASE("from_euler(to_euler(q)) is q for every rotation, lock included", "[euler]", HAMILTON_ALL_REAL_TYPES) {
    using T = TestType;
    rng g(303);
    for (euler_order o : all_orders)
        for (euler_frame f : all_frames)
            for (int n = 0; n < 300; ++n) {
                const quat<T> q = random_unit<T>(g);
                const euler_result<T> r = to_euler(q, o, f);
                INFO(name(o) << " " << name(f) << " q " << Catch::Detail::stringify(q));
                CHECK(in_ranges(r.angles, o));
                CHECK(rotation_error_ulps(from_euler(r.angles, o, f), ref(q)) <= rebuild_ulps);
                // q and -q are the same rotation and give the same angles.
                const euler_result<T> rn = to_euler(-q, o, f);
                CHECK(angle_distance(rn.angles.a0, r.angles.a0) <= outer_tolerance<T>(lock_distance<T>(o, r.angles.a1)));
                CHECK(rn.angles.a1 == r.angles.a1);
            }
}

TEMPLATE_TEST_CASE("to_euler at gimbal lock: flag, snapped middle angle, a2 = 0, a0 carries the rotation",
                   "[euler][lock]", HAMILTON_ALL_REAL_TYPES) {
    using T = TestType;
    const T pi = hamilton::pi<T>;
    rng g(304);
    for (euler_order o : all_orders)
        for (euler_frame f : all_frames) {
            const std::array<T, 2> singular = is_proper_euler(o) ? std::array<T, 2>{T(0), pi}
                                                                 : std::array<T, 2>{-pi / 2, pi / 2};
            for (T s : singular)
                for (int n = 0; n < 100; ++n) {
                    const euler_angles<T> a{uniform<T>(g, -T(3), T(3)), s, uniform<T>(g, -T(3), T(3))};
                    const quat<T> q = from_euler(a, o, f);
                    const euler_result<T> r = to_euler(q, o, f);
                    INFO(name(o) << " " << name(f) << " in " << a.a0 << " " << a.a1 << " " << a.a2 << " out "
                                 << r.angles.a0 << " " << r.angles.a1 << " " << r.angles.a2);
                    CHECK(r.gimbal_lock);
                    CHECK(r.angles.a1 == s);
                    CHECK(r.angles.a2 == T(0));
                    CHECK(in_ranges(r.angles, o));
                    CHECK(rotation_error_ulps(from_euler(r.angles, o, f), ref(q)) <= rebuild_ulps);

                    // 1e-7 rad inside the range: within float's lock threshold (9.5e-7 rad) but far
                    // outside double's (1.8e-15 rad) and long double's.
                    const T inside = s == pi || s == pi / 2 ? s - T(1e-7) : s + T(1e-7);
                    const euler_angles<T> b{a.a0, inside, a.a2};
                    const quat<T> qb = from_euler(b, o, f);
                    const euler_result<T> rb = to_euler(qb, o, f);
                    CHECK(rotation_error_ulps(from_euler(rb.angles, o, f), ref(qb)) <= rebuild_ulps);
                    CHECK(in_ranges(rb.angles, o));
                    if (std::is_same_v<T, float>) {
                        CHECK(rb.gimbal_lock);
                        CHECK(rb.angles.a2 == T(0));
                    } else {
                        CHECK_FALSE(rb.gimbal_lock);
                        const long double d = lock_distance<T>(o, b.a1);
                        CHECK(angle_distance(rb.angles.a0, b.a0) <= outer_tolerance<T>(d));
                        CHECK(angle_distance(rb.angles.a2, b.a2) <= outer_tolerance<T>(d));
                    }
                }
        }
}

TEST_CASE("to_euler at lock: hand-computed canonical triples", "[euler][lock]") {
    const double h = 0.5 * 3.14159265358979323846;
    // qx(0.3) qy(pi/2) qz(0.5) = qx(0.8) qy(pi/2): intrinsic xyz keeps the sum in a0.
    auto r = to_euler(from_euler(euler_angles<double>{0.3, h, 0.5}, euler_order::xyz, euler_frame::intrinsic),
                      euler_order::xyz, euler_frame::intrinsic);
    CHECK(r.gimbal_lock);
    CHECK(error_ulps(r.angles.a0, 0.8L) <= 8);
    CHECK(r.angles.a1 == h);
    CHECK(r.angles.a2 == 0);
    // qz(0.5) qy(pi/2) qx(0.3) = qz(0.2) qy(pi/2) = qy(pi/2) qx(-0.2): extrinsic xyz gives a0 = -0.2.
    r = to_euler(from_euler(euler_angles<double>{0.3, h, 0.5}, euler_order::xyz, euler_frame::extrinsic),
                 euler_order::xyz, euler_frame::extrinsic);
    CHECK(r.gimbal_lock);
    CHECK(error_ulps(r.angles.a0, -0.2L) <= 8);
    CHECK(r.angles.a2 == 0);
    // Proper zxz at a1 = 0: qz(0.4) qz(0.7) = qz(1.1).
    r = to_euler(from_euler(euler_angles<double>{0.4, 0, 0.7}, euler_order::zxz, euler_frame::intrinsic),
                 euler_order::zxz, euler_frame::intrinsic);
    CHECK(r.gimbal_lock);
    CHECK(error_ulps(r.angles.a0, 1.1L) <= 8);
    CHECK(r.angles.a1 == 0);
    CHECK(r.angles.a2 == 0);
    // The identity in every convention: all zero (proper orders lock at a1 = 0).
    for (euler_order o : all_orders)
        for (euler_frame f : all_frames) {
            const auto id = to_euler(quatd{}, o, f);
            CHECK(id.angles == euler_angles<double>{0, 0, 0});
            CHECK(id.gimbal_lock == is_proper_euler(o));
        }
}

TEMPLATE_TEST_CASE("to_euler: degenerate and scaled input", "[euler]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
    for (const quat<T>& bad : {quat<T>{0, 0, 0, 0}, quat<T>{nan, 0, 0, 1}, quat<T>{0, inf, 0, 1}}) {
        const euler_result<T> r = to_euler(bad, euler_order::zyx, euler_frame::intrinsic);
        CHECK(hamilton::test::is_nan(r.angles.a0));
        CHECK(hamilton::test::is_nan(r.angles.a1));
        CHECK(hamilton::test::is_nan(r.angles.a2));
        CHECK_FALSE(r.gimbal_lock);
    }
    CHECK(hamilton::test::is_nan(from_euler(euler_angles<T>{nan, 0, 0}, euler_order::xyz, euler_frame::intrinsic).w));
    // The magnitude cancels: a tiny or huge multiple of q has q's angles.
    rng g(305);
    for (int n = 0; n < 100; ++n) {
        const quat<T> q = random_unit<T>(g);
        const euler_result<T> r = to_euler(q, euler_order::yzx, euler_frame::extrinsic);
        for (T scale : {T(1e-30), T(1e30)}) {
            const euler_result<T> s = to_euler(q * scale, euler_order::yzx, euler_frame::extrinsic);
            const long double tol = outer_tolerance<T>(lock_distance<T>(euler_order::yzx, r.angles.a1));
            CHECK(angle_distance(s.angles.a0, r.angles.a0) <= tol);
            CHECK(angle_distance(s.angles.a1, r.angles.a1) <= tol);
            CHECK(angle_distance(s.angles.a2, r.angles.a2) <= tol);
        }
    }
}

// Closest-to-reference extraction ------------------------------------------------------------

TEMPLATE_TEST_CASE("to_euler_closest returns the input triple when the reference is near it",
                   "[euler][closest]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(306);
    for (euler_order o : all_orders)
        for (euler_frame f : all_frames)
            for (int n = 0; n < 100; ++n) {
                // Any angles (not range-reduced, either branch), away from lock.
                euler_angles<T> a = random_in_range<T>(g, o, 0.05L);
                const T turn = T(2) * hamilton::pi<T>;
                a.a0 += turn * T(int(g() % 5) - 2);
                a.a2 += turn * T(int(g() % 5) - 2);
                if (g() % 2) {  // the other branch, also shifted
                    a = {a.a0 + hamilton::pi<T>, is_proper_euler(o) ? -a.a1 : hamilton::pi<T> - a.a1, a.a2 - hamilton::pi<T>};
                }
                a.a1 += turn * T(int(g() % 3) - 1);
                const euler_angles<T> nudged{a.a0 + T(0.3), a.a1 - T(0.2), a.a2 + T(0.25)};
                const quat<T> q = from_euler(a, o, f);
                const euler_result<T> r = to_euler_closest(q, o, f, nudged);
                const long double tol = 8 * outer_tolerance<T>(lock_distance<T>(o, r.angles.a1));
                INFO(name(o) << " " << name(f) << " in " << a.a0 << " " << a.a1 << " " << a.a2 << " out "
                             << r.angles.a0 << " " << r.angles.a1 << " " << r.angles.a2);
                CHECK_FALSE(r.gimbal_lock);
                CHECK(std::fabs((long double)r.angles.a0 - a.a0) <= tol);
                CHECK(std::fabs((long double)r.angles.a1 - a.a1) <= tol);
                CHECK(std::fabs((long double)r.angles.a2 - a.a2) <= tol);
            }
}

TEMPLATE_TEST_CASE("to_euler_closest is no farther than any equivalent triple found by brute force",
                   "[euler][closest]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    const T pi = hamilton::pi<T>;
    rng g(307);
    for (euler_order o : all_orders)
        for (euler_frame f : all_frames)
            for (int n = 0; n < 6; ++n) {
                const quat<T> q = random_unit<T>(g);
                const euler_angles<T> reference{uniform<T>(g, -T(10), T(10)), uniform<T>(g, -T(10), T(10)),
                                                uniform<T>(g, -T(10), T(10))};
                const euler_result<T> r = to_euler_closest(q, o, f, reference);
                INFO(name(o) << " " << name(f));
                CHECK(rotation_error_ulps(from_euler(r.angles, o, f), ref(q)) <= rebuild_ulps);
                // Candidates: canonical angles moved by multiples of pi, middle angle of either sign;
                // keep those that rebuild q (a test independent of the header's branch formula).
                const euler_angles<T> c = to_euler(q, o, f).angles;
                long double best = std::numeric_limits<long double>::infinity();
                for (int s1 = -1; s1 <= 1; s1 += 2)
                    for (int m0 = -5; m0 <= 5; ++m0)
                        for (int m1 = -5; m1 <= 5; ++m1)
                            for (int m2 = -5; m2 <= 5; ++m2) {
                                const euler_angles<T> cand{c.a0 + T(m0) * pi, T(s1) * c.a1 + T(m1) * pi,
                                                           c.a2 + T(m2) * pi};
                                if (distance2(cand, reference) >= best) continue;
                                if (rotation_error_ulps(from_euler(cand, o, f), ref(q)) > 64) continue;
                                best = distance2(cand, reference);
                            }
                CHECK(distance2(r.angles, reference) <= best * (1 + 1e-5L) + 1e-5L);
            }
}

TEMPLATE_TEST_CASE("to_euler_closest at lock picks the nearest point of the one-parameter family",
                   "[euler][closest][lock]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    const T pi = hamilton::pi<T>;
    rng g(308);
    for (euler_order o : all_orders)
        for (euler_frame f : all_frames) {
            const T s = is_proper_euler(o) ? (g() % 2 ? pi : T(0)) : (g() % 2 ? pi / 2 : -pi / 2);
            for (int n = 0; n < 20; ++n) {
                const euler_angles<T> a{uniform<T>(g, -T(3), T(3)), s, uniform<T>(g, -T(3), T(3))};
                const quat<T> q = from_euler(a, o, f);
                const euler_angles<T> reference{uniform<T>(g, -T(8), T(8)), s + uniform<T>(g, -T(0.5), T(0.5)),
                                                uniform<T>(g, -T(8), T(8))};
                const euler_result<T> r = to_euler_closest(q, o, f, reference);
                INFO(name(o) << " " << name(f));
                CHECK(r.gimbal_lock);
                CHECK(r.angles.a1 == s);
                CHECK(rotation_error_ulps(from_euler(r.angles, o, f), ref(q)) <= rebuild_ulps);
                // Brute force over the family, independent of the header: for a0 = t on a fine grid,
                // the remaining factor of q is one rotation about the third axis; read its angle,
                // take the 2 pi shift nearest the reference, and keep the nearest triple.
                const auto ax = letters(o);
                const quat<long double> q1 = from_axis_angle(unit_axis<long double>(ax[1]), (long double)s);
                const auto objective = [&](long double t) {
                    const quat<long double> q0 = from_axis_angle(unit_axis<long double>(ax[0]), t);
                    const quat<long double> ql = ref(q);
                    const quat<long double> rest = f == euler_frame::intrinsic ? inverse(q0 * q1) * ql
                                                                               : ql * inverse(q1 * q0);
                    const long double c = ax[2] == 0 ? rest.x : ax[2] == 1 ? rest.y : rest.z;
                    long double a2 = 2 * std::atan2(c, rest.w);
                    const long double turn = 2 * hamilton::pi<long double>;
                    a2 += turn * std::round(((long double)reference.a2 - a2) / turn);
                    const long double d0 = t - reference.a0, d2 = a2 - reference.a2;
                    return d0 * d0 + d2 * d2;
                };
                // A coarse scan of a0 over +-8 rad around the reference, then a fine one around its best.
                long double best = std::numeric_limits<long double>::infinity(), best_t = reference.a0;
                for (int k = -400; k <= 400; ++k) {
                    const long double t = (long double)reference.a0 + k * 0.02L, v = objective(t);
                    if (v < best) best = v, best_t = t;
                }
                const long double centre = best_t;
                for (int k = -100; k <= 100; ++k) best = std::min(best, objective(centre + k * 0.0002L));
                const long double d1 = (long double)r.angles.a1 - reference.a1;
                best += d1 * d1;
                // Ours is the exact minimum up to T's rounding of angles of magnitude <= 10.
                CHECK(std::sqrt(distance2(r.angles, reference)) <= std::sqrt(best) + 10 * angle_ulps * eps<T>);
            }
        }
}

TEMPLATE_TEST_CASE("to_euler_closest follows an editor's path without 2 pi jumps or branch flips",
                   "[euler][closest]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    for (euler_order o : all_orders)
        for (euler_frame f : all_frames) {
            // The user drags a0 and a2 through several turns while a1 sweeps its whole range and beyond.
            euler_angles<T> previous{T(0.1), is_proper_euler(o) ? T(0.6) : T(0.2), T(-0.3)};
            for (int k = 1; k <= 2000; ++k) {
                const T t = T(k) * T(0.01);
                const euler_angles<T> a{T(0.1) + t, (is_proper_euler(o) ? T(0.6) : T(0.2)) + T(0.3) * std::sin(t),
                                        T(-0.3) - T(2) * t};
                const euler_result<T> r = to_euler_closest(from_euler(a, o, f), o, f, previous);
                INFO(name(o) << " " << name(f) << " step " << k);
                const long double tol = 8 * outer_tolerance<T>(lock_distance<T>(o, a.a1));
                CHECK(std::fabs((long double)r.angles.a0 - a.a0) <= tol);
                CHECK(std::fabs((long double)r.angles.a1 - a.a1) <= tol);
                CHECK(std::fabs((long double)r.angles.a2 - a.a2) <= tol);
                previous = r.angles;
            }
        }
}

// GLM -----------------------------------------------------------------------------------------

TEMPLATE_TEST_CASE("glm::eulerAngles/pitch/yaw/roll agree with extrinsic xyz away from lock",
                   "[euler][glm]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(309);
    for (int n = 0; n < 2000; ++n) {
        const quat<T> q = random_unit<T>(g);
        const euler_result<T> r = to_euler(q, euler_order::xyz, euler_frame::extrinsic);
        const long double d = lock_distance<T>(euler_order::xyz, r.angles.a1);
        if (d < 0.1L) continue;  // GLM's asin-based yaw loses accuracy near lock; see below
        const auto e = glm::eulerAngles(to_glm(q));
        // GLM's asin(yaw) has condition 1 / cos(yaw): allow it that much.
        const long double tol = outer_tolerance<T>(d) + 4 * (long double)eps<T> / std::cos((long double)r.angles.a1);
        CHECK(angle_distance(e.x, r.angles.a0) <= tol);
        CHECK(angle_distance(e.y, r.angles.a1) <= tol);
        CHECK(angle_distance(e.z, r.angles.a2) <= tol);
        CHECK(angle_distance(glm::pitch(to_glm(q)), r.angles.a0) <= tol);
        CHECK(angle_distance(glm::yaw(to_glm(q)), r.angles.a1) <= tol);
        CHECK(angle_distance(glm::roll(to_glm(q)), r.angles.a2) <= tol);
        // glm::quat(vec3) is the extrinsic xyz constructor.
        const glm::vec<3, T, glm::defaultp> v(r.angles.a0, r.angles.a1, r.angles.a2);
        CHECK(rotation_error_ulps(from_glm(glm::qua<T, glm::defaultp>(v)),
                                  ref(from_euler(r.angles, euler_order::xyz, euler_frame::extrinsic))) <= 2 * from_euler_ulps);
    }
}

namespace {
// GLM's angles rebuilt with GLM's own extrinsic xyz constructor, as a rotation error against q.
template <class T>
double glm_rebuild_error(const quat<T>& q) {
    const auto e = glm::eulerAngles(to_glm(q));
    return rotation_error_ulps(from_glm(glm::qua<T, glm::defaultp>(e)), ref(q));
}
template <class T>
double ours_rebuild_error(const quat<T>& q) {
    const euler_result<T> r = to_euler(q, euler_order::xyz, euler_frame::extrinsic);
    return rotation_error_ulps(from_euler(r.angles, euler_order::xyz, euler_frame::extrinsic), ref(q));
}
}  // namespace

// GLM's wrong answers at exact lock are rounding noise in GLM's own code, so their value depends
// on the compiler: named by HAMILTON_TEST_CLANG (and HAMILTON_TEST_FMA) below.
#if defined(__clang__)
#define HAMILTON_TEST_CLANG 1
#else
#define HAMILTON_TEST_CLANG 0
#endif

TEST_CASE("GLM eulerAngles is wrong at and near gimbal lock, ours rebuilds q", "[euler][glm][lock]") {
    const float hf = 1.57079637f;           // float(pi/2)
    const double hd = 1.5707963267948966;   // double(pi/2)
    const auto qf = [](float a, float b, float c) {
        return from_euler(euler_angles<float>{a, b, c}, euler_order::xyz, euler_frame::extrinsic);
    };
    const auto qd = [](double a, double b, double c) {
        return from_euler(euler_angles<double>{a, b, c}, euler_order::xyz, euler_frame::extrinsic);
    };
    SECTION("float, exact lock (pitch -0.4, yaw 90 deg, roll 0): GLM's roll is 180 degrees off") {
        const quatf q = qf(-0.4f, hf, 0.0f);
        const auto e = glm::eulerAngles(to_glm(q));
        // roll = +-pi: a half-turn flip. GLM's atan2 arguments are rounding noise at the lock, so the
        // wrong angle depends on how GLM's code is rounded: pi with g++ at baseline x86-64; with FMA
        // contraction (2.73 at -O3 -march=native) and with clang (1.46) another wrong angle. The
        // rebuild check below shows it is a different rotation in every build.
        // Fast math: reassociation may cancel the noise exactly (g++: roll 0, and GLM's triple then
        // rebuilds q to about 1000 ulps), or leave a wrong angle as in the other builds.
        if (HAMILTON_TEST_FAST_MATH) {
            CHECK((e.z == 0.0f || std::fabs(e.z) > 0.1f));
            CHECK((e.z == 0.0f || glm_rebuild_error(q) > 1e6));
        } else {
            if (HAMILTON_TEST_FMA || HAMILTON_TEST_CLANG) CHECK(std::fabs(e.z) > 0.1f);
            else CHECK(std::fabs(e.z) == Approx(3.14159265).margin(1e-6));
            CHECK(glm_rebuild_error(q) > 1e6);  // GLM's triple is a different rotation
        }
        CHECK(ours_rebuild_error(q) <= rebuild_ulps);
        const auto r = to_euler(q, euler_order::xyz, euler_frame::extrinsic);
        CHECK(r.gimbal_lock);
        CHECK(error_ulps(r.angles.a0, -0.4L) <= 4);
        CHECK(r.angles.a2 == 0.0f);
    }
    SECTION("double, exact lock (0.3, 90 deg, 0.5): GLM adds a roll from rounding noise") {
        const quatd q = qd(0.3, hd, 0.5);
        CHECK(glm_rebuild_error(q) > 1e12);
        CHECK(ours_rebuild_error(q) <= rebuild_ulps);
    }
    SECTION("double, exact lock at -90 deg (1, -90 deg, -2): GLM's roll is pi") {
        const quatd q = qd(1, -hd, -2);
        const auto e = glm::eulerAngles(to_glm(q));
        // The same rounding-noise roll: with FMA contraction and with clang another wrong angle (1.83).
        if (HAMILTON_TEST_FAST_MATH) {  // as above: the noise may cancel exactly (g++: roll 0)
            CHECK((e.z == 0.0 || std::fabs(e.z) > 0.1));
            CHECK((e.z == 0.0 || glm_rebuild_error(q) > 1e12));
        } else {
            if (HAMILTON_TEST_FMA || HAMILTON_TEST_CLANG) CHECK(std::fabs(e.z) > 0.1);
            else CHECK(std::fabs(e.z) == Approx(3.14159265358979).margin(1e-9));
            CHECK(glm_rebuild_error(q) > 1e12);
        }
        CHECK(ours_rebuild_error(q) <= rebuild_ulps);
    }
    SECTION("float, 1e-7 rad from lock: GLM's angles are another rotation") {
        const quatf q = qf(0.3f, hf - 1e-7f, 0.5f);
        CHECK(glm_rebuild_error(q) > 1e6);
        CHECK(ours_rebuild_error(q) <= rebuild_ulps);
    }
    SECTION("float, 1e-4 rad from lock: GLM's yaw (asin) is off by 3e-4 rad") {
        const quatf q = qf(0.0f, hf - 1e-4f, 0.7f);
        const auto e = glm::eulerAngles(to_glm(q));
        const long double want = (long double)(hf - 1e-4f);
        CHECK(std::fabs(e.y - want) > 1e-4L);
        const auto r = to_euler(q, euler_order::xyz, euler_frame::extrinsic);
        CHECK_FALSE(r.gimbal_lock);
        CHECK(std::fabs(r.angles.a1 - want) <= 4 * 1.2e-7L);
        CHECK(glm_rebuild_error(q) > 100);
        CHECK(ours_rebuild_error(q) <= rebuild_ulps);
    }
}

TEMPLATE_TEST_CASE("GLM eulerAngles at exact lock: how often it is wrong, and ours never", "[euler][glm][lock]",
                   HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(310);
    int glm_wrong = 0, total = 0;
    for (int n = 0; n < 500; ++n)
        for (T s : {hamilton::pi<T> / 2, -hamilton::pi<T> / 2}) {
            const quat<T> q = from_euler(euler_angles<T>{uniform<T>(g, -T(3), T(3)), s, uniform<T>(g, -T(3), T(3))},
                                         euler_order::xyz, euler_frame::extrinsic);
            ++total;
            if (glm_rebuild_error(q) > 1000) ++glm_wrong;
            CHECK(ours_rebuild_error(q) <= rebuild_ulps);
        }
    INFO("GLM wrong in " << glm_wrong << " of " << total);
    CHECK(glm_wrong > total / 4);  // documents the defect: GLM fails on a large share of locked inputs
}

namespace {
template <class T>
using glm_mat4 = glm::mat<4, 4, T, glm::defaultp>;
template <class T>
struct glm_sequence {
    euler_order order;
    glm_mat4<T> (*make)(T const&, T const&, T const&);
    void (*extract)(glm_mat4<T> const&, T&, T&, T&);
};
template <class T>
std::array<glm_sequence<T>, 12> glm_sequences() {
    return {{{euler_order::xyz, &glm::eulerAngleXYZ<T>, &glm::extractEulerAngleXYZ<T>},
             {euler_order::xzy, &glm::eulerAngleXZY<T>, &glm::extractEulerAngleXZY<T>},
             {euler_order::yxz, &glm::eulerAngleYXZ<T>, &glm::extractEulerAngleYXZ<T>},
             {euler_order::yzx, &glm::eulerAngleYZX<T>, &glm::extractEulerAngleYZX<T>},
             {euler_order::zxy, &glm::eulerAngleZXY<T>, &glm::extractEulerAngleZXY<T>},
             {euler_order::zyx, &glm::eulerAngleZYX<T>, &glm::extractEulerAngleZYX<T>},
             {euler_order::xyx, &glm::eulerAngleXYX<T>, &glm::extractEulerAngleXYX<T>},
             {euler_order::xzx, &glm::eulerAngleXZX<T>, &glm::extractEulerAngleXZX<T>},
             {euler_order::yxy, &glm::eulerAngleYXY<T>, &glm::extractEulerAngleYXY<T>},
             {euler_order::yzy, &glm::eulerAngleYZY<T>, &glm::extractEulerAngleYZY<T>},
             {euler_order::zxz, &glm::eulerAngleZXZ<T>, &glm::extractEulerAngleZXZ<T>},
             {euler_order::zyz, &glm::eulerAngleZYZ<T>, &glm::extractEulerAngleZYZ<T>}}};
}
template <class T>
double matrix_error_ulps(const glm_mat4<T>& m, const mat3<T>& ours) {
    double worst = 0;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r)
            worst = std::max(worst, std::fabs(double(m[c][r]) - double(ours(std::size_t(r), std::size_t(c)))) /
                                        double(eps<T>));
    return worst;
}
template <class T>
glm_mat4<T> to_glm_mat4(const mat3<T>& m) {
    glm_mat4<T> g(T(1));
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) g[c][r] = m(std::size_t(r), std::size_t(c));
    return g;
}
}  // namespace

TEMPLATE_TEST_CASE("gtx/euler_angles eulerAngleABC(t1, t2, t3) is intrinsic abc, and extractEulerAngleABC agrees",
                   "[euler][glm]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(311);
    for (const glm_sequence<T>& s : glm_sequences<T>())
        for (int n = 0; n < 200; ++n) {
            const euler_angles<T> a = random_in_range<T>(g, s.order, 0.1L);
            INFO(name(s.order) << " " << a.a0 << " " << a.a1 << " " << a.a2);
            // The matrix: GLM's "X * Y * Z" is M = X(t1) Y(t2) Z(t3), i.e. intrinsic.
            const quat<T> q = from_euler(a, s.order, euler_frame::intrinsic);
            CHECK(matrix_error_ulps(s.make(a.a0, a.a1, a.a2), to_mat3(q)) <= 2 * from_euler_ulps);
            // The extraction: GLM's ranges are ours, so the raw angles agree away from lock.
            T t1, t2, t3;
            s.extract(to_glm_mat4(to_mat3(q)), t1, t2, t3);
            const euler_result<T> r = to_euler(q, s.order, euler_frame::intrinsic);
            const long double tol = 4 * outer_tolerance<T>(lock_distance<T>(s.order, a.a1));
            CHECK(angle_distance(t1, r.angles.a0) <= tol);
            CHECK(angle_distance(t2, r.angles.a1) <= tol);
            CHECK(angle_distance(t3, r.angles.a2) <= tol);
        }
}

TEMPLATE_TEST_CASE("gtx/euler_angles extractEulerAngleABC at lock: rebuilt rotation vs ours", "[euler][glm][lock]",
                   HAMILTON_REAL_TYPES) {
    using T = TestType;
    const T pi = hamilton::pi<T>;
    rng g(312);
    for (const glm_sequence<T>& s : glm_sequences<T>()) {
        const std::array<T, 2> singular = is_proper_euler(s.order) ? std::array<T, 2>{T(0), pi}
                                                                   : std::array<T, 2>{-pi / 2, pi / 2};
        for (T m : singular)
            for (int n = 0; n < 50; ++n) {
                const euler_angles<T> a{uniform<T>(g, -T(3), T(3)), m, uniform<T>(g, -T(3), T(3))};
                const quat<T> q = from_euler(a, s.order, euler_frame::intrinsic);
                T t1, t2, t3;
                s.extract(to_glm_mat4(to_mat3(q)), t1, t2, t3);
                const quat<T> glm_back = from_euler(euler_angles<T>{t1, t2, t3}, s.order, euler_frame::intrinsic);
                const euler_result<T> r = to_euler(q, s.order, euler_frame::intrinsic);
                INFO(name(s.order) << " " << a.a0 << " " << a.a1 << " " << a.a2 << " glm " << t1 << " " << t2 << " " << t3);
                // GLM's matrix method stays a valid decomposition at lock (its third angle absorbs
                // the noise of the first), but does not say lock occurred nor give a canonical triple.
                CHECK(rotation_error_ulps(glm_back, ref(q)) <= 64);
                CHECK(r.gimbal_lock);
                CHECK(r.angles.a2 == T(0));
                CHECK(rotation_error_ulps(from_euler(r.angles, s.order, euler_frame::intrinsic), ref(q)) <= rebuild_ulps);
            }
    }
}

// Named conventions, each against the engine's documented formula written out here --------------

TEMPLATE_TEST_CASE("aerospace yaw-pitch-roll: intrinsic z-y'-x'' against the textbook formulas",
                   "[euler][conventions]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(313);
    for (int n = 0; n < 500; ++n) {
        const euler_angles<T> a = random_in_range<T>(g, euler_order::zyx, 0.05L);
        const long double yaw = a.a0, pitch = a.a1, roll = a.a2;
        const long double cy = std::cos(yaw / 2), sy = std::sin(yaw / 2), cp = std::cos(pitch / 2),
                          sp = std::sin(pitch / 2), cr = std::cos(roll / 2), sr = std::sin(roll / 2);
        const quat<long double> want{sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy,
                                     cr * cp * sy - sr * sp * cy, cr * cp * cy + sr * sp * sy};
        const quat<T> q = from_yaw_pitch_roll(yaw_pitch_roll<T>{a.a0, a.a1, a.a2});
        CHECK(error_ulps(q, want) <= from_euler_ulps);
        // Textbook extraction: roll = atan2(2(wx + yz), 1 - 2(x² + y²)), pitch = asin(2(wy - xz)),
        // yaw = atan2(2(wz + xy), 1 - 2(y² + z²)).
        const quat<long double> l = ref(q);
        const long double want_roll = std::atan2(2 * (l.w * l.x + l.y * l.z), 1 - 2 * (l.x * l.x + l.y * l.y));
        const long double want_pitch = std::asin(2 * (l.w * l.y - l.x * l.z));
        const long double want_yaw = std::atan2(2 * (l.w * l.z + l.x * l.y), 1 - 2 * (l.y * l.y + l.z * l.z));
        const yaw_pitch_roll<T> y = to_yaw_pitch_roll(q);
        const long double tol = outer_tolerance<T>(lock_distance<T>(euler_order::zyx, a.a1));
        CHECK(angle_distance(y.yaw, want_yaw) <= tol);
        CHECK(angle_distance(y.pitch, want_pitch) <= tol);
        CHECK(angle_distance(y.roll, want_roll) <= tol);
    }
}

TEMPLATE_TEST_CASE("Unity Quaternion.Euler(x, y, z) and eulerAngles", "[euler][conventions][unity]",
                   HAMILTON_REAL_TYPES) {
    using T = TestType;
    // Unity.Mathematics quaternion.EulerZXY (the order Quaternion.Euler documents: z, then x, then y,
    // about fixed axes), written out: with s = sin(angle/2), c = cos(angle/2) per axis,
    //   x = sx cy cz + sy sz cx, y = sy cx cz - sx sz cy, z = sz cx cy - sx sy cz, w = cx cy cz + sy sz sx.
    const auto unity = [](long double xd, long double yd, long double zd) {
        const long double k = 3.141592653589793238462643383279502884L / 360;  // degrees to half radians
        const long double sx = std::sin(xd * k), cx = std::cos(xd * k), sy = std::sin(yd * k), cy = std::cos(yd * k),
                          sz = std::sin(zd * k), cz = std::cos(zd * k);
        return quat<long double>{sx * cy * cz + sy * sz * cx, sy * cx * cz - sx * sz * cy,
                                 sz * cx * cy - sx * sy * cz, cx * cy * cz + sy * sz * sx};
    };
    rng g(314);
    for (int n = 0; n < 500; ++n) {
        const vec3<T> e{uniform<T>(g, T(-720), T(720)), uniform<T>(g, T(-720), T(720)), uniform<T>(g, T(-720), T(720))};
        const quat<T> q = from_unity_euler_deg(e);
        CHECK(rotation_error_ulps(q, unity(e.x, e.y, e.z)) <= from_euler_ulps);
        // eulerAngles: each in [0, 360), x in [0, 90] or [270, 360), and it rebuilds q.
        const vec3<T> back = to_unity_euler_deg(q);
        CHECK(back.x >= T(0));
        CHECK(back.x < T(360));
        CHECK(back.y >= T(0));
        CHECK(back.y < T(360));
        CHECK(back.z >= T(0));
        CHECK(back.z < T(360));
        CHECK((back.x <= T(90) || back.x >= T(270)));
        CHECK(rotation_error_ulps(from_unity_euler_deg(back), ref(q)) <= rebuild_ulps);
        // Inside the ranges (and away from lock) the angles come back.
        const vec3<T> inside{uniform<T>(g, T(0), T(85)) + (g() % 2 ? T(0) : T(275)), uniform<T>(g, T(0), T(359.9)),
                             uniform<T>(g, T(0), T(359.9))};
        const vec3<T> again = to_unity_euler_deg(from_unity_euler_deg(inside));
        const long double tol_deg = 180 / 3.14159265358979L * outer_tolerance<T>(5 * 3.14159265358979L / 180);
        CHECK(std::fabs(again.x - (long double)inside.x) <= tol_deg);
        CHECK(std::fabs(again.y - (long double)inside.y) <= tol_deg);
        CHECK(std::fabs(again.z - (long double)inside.z) <= tol_deg);
    }
    // Quaternion.Euler(0, 30, 0) is 30 degrees about y.
    CHECK(error_ulps(from_unity_euler_deg(vec3<T>{0, 30, 0}), quat<long double>{0, std::sin(0.2617993877991494365L), 0,
                                                                                   std::cos(0.2617993877991494365L)}) <= 4);
    // At lock (x = 90) z is 0 and y carries the rotation: Euler(90, 10, 20) == Euler(90, 350, 0)
    // (about fixed axes, z then x(90) then y: z by 20 becomes y by -20).
    const vec3<T> lock = to_unity_euler_deg(from_unity_euler_deg(vec3<T>{90, 10, 20}));
    CHECK(lock.x == Approx(90).margin(1e-4));
    CHECK(lock.y == Approx(350).margin(1e-3));
    CHECK(lock.z == T(0));
    // Negative angles come back in [0, 360): -10 about x is 350.
    CHECK(to_unity_euler_deg(from_unity_euler_deg(vec3<T>{-10, -20, -30})).x == Approx(350).epsilon(1e-5));
}

TEMPLATE_TEST_CASE("Unreal FRotator(pitch, yaw, roll) against FRotator::Quaternion()", "[euler][conventions][unreal]",
                   HAMILTON_REAL_TYPES) {
    using T = TestType;
    // FRotator::Quaternion(), written out: SP, CP = sin, cos(pitch/2) etc.,
    //   X = CR SP SY - SR CP CY, Y = -CR SP CY - SR CP SY, Z = CR CP SY - SR SP CY, W = CR CP CY + SR SP SY.
    const auto unreal = [](long double p, long double y, long double r) {
        const long double k = 3.141592653589793238462643383279502884L / 360;
        const long double sp = std::sin(p * k), cp = std::cos(p * k), sy = std::sin(y * k), cy = std::cos(y * k),
                          sr = std::sin(r * k), cr = std::cos(r * k);
        return quat<long double>{cr * sp * sy - sr * cp * cy, -cr * sp * cy - sr * cp * sy,
                                 cr * cp * sy - sr * sp * cy, cr * cp * cy + sr * sp * sy};
    };
    rng g(315);
    for (int n = 0; n < 500; ++n) {
        const unreal_rotator<T> rot{uniform<T>(g, T(-89), T(89)), uniform<T>(g, T(-179), T(179)),
                                    uniform<T>(g, T(-179), T(179))};
        const quat<T> q = from_unreal_rotator(rot);
        CHECK(rotation_error_ulps(q, unreal(rot.pitch, rot.yaw, rot.roll)) <= from_euler_ulps);
        const unreal_rotator<T> back = to_unreal_rotator(q);
        CHECK(back.pitch >= T(-90));
        CHECK(back.pitch <= T(90));
        CHECK(back.yaw > T(-180));
        CHECK(back.yaw <= T(180));
        CHECK(back.roll > T(-180));
        CHECK(back.roll <= T(180));
        const long double tol_deg = 180 / 3.14159265358979L * outer_tolerance<T>(3.14159265358979L / 180);
        CHECK(std::fabs(back.pitch - (long double)rot.pitch) <= tol_deg);
        CHECK(std::fabs(back.yaw - (long double)rot.yaw) <= tol_deg);
        CHECK(std::fabs(back.roll - (long double)rot.roll) <= tol_deg);
        const quat<T> u = random_unit<T>(g);
        CHECK(rotation_error_ulps(from_unreal_rotator(to_unreal_rotator(u)), ref(u)) <= rebuild_ulps);
    }
    // FRotator(0, 90, 0): yaw 90 degrees about z.
    CHECK(error_ulps(from_unreal_rotator(unreal_rotator<T>{0, 90, 0}),
                     quat<long double>{0, 0, std::sqrt(0.5L), std::sqrt(0.5L)}) <= 4);
    // Positive pitch is a negative right-handed angle about y (nose up in Unreal's left-handed frame).
    CHECK(from_unreal_rotator(unreal_rotator<T>{30, 0, 0}).y < T(0));
    // Lock: pitch 90 -> roll 0.
    const unreal_rotator<T> lock = to_unreal_rotator(from_unreal_rotator(unreal_rotator<T>{90, 10, 20}));
    CHECK(lock.pitch == Approx(90).margin(1e-4));
    CHECK(lock.roll == T(0));
}

TEMPLATE_TEST_CASE("Blender XYZ Euler against eul_to_quat", "[euler][conventions][blender]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    // Blender's eul_to_quat (XYZ order), written out, with i, j, h the halves of eul[0..2]:
    //   w = cj ci ch + sj si sh, x = cj si ch - sj ci sh, y = cj si sh + sj ci ch, z = cj ci sh - sj si ch.
    const auto blender = [](long double e0, long double e1, long double e2) {
        const long double ci = std::cos(e0 / 2), si = std::sin(e0 / 2), cj = std::cos(e1 / 2), sj = std::sin(e1 / 2),
                          ch = std::cos(e2 / 2), sh = std::sin(e2 / 2);
        const long double cc = ci * ch, cs = ci * sh, sc = si * ch, ss = si * sh;
        return quat<long double>{cj * sc - sj * cs, cj * ss + sj * cc, cj * cs - sj * sc, cj * cc + sj * ss};
    };
    rng g(316);
    for (int n = 0; n < 500; ++n) {
        const vec3<T> e = random_vec3<T>(g, T(6));
        const quat<T> q = from_blender_euler(e);
        CHECK(error_ulps(q, blender(e.x, e.y, e.z)) <= from_euler_ulps);
        CHECK(rotation_error_ulps(from_blender_euler(to_blender_euler(q)), ref(q)) <= rebuild_ulps);
    }
}

TEST_CASE("named conventions are the stated plain conventions", "[euler][conventions]") {
    const euler_angles<double> a{0.3, -0.7, 1.9};
    CHECK(from_yaw_pitch_roll(yaw_pitch_roll<double>{0.3, -0.7, 1.9}) ==
          from_euler(a, euler_order::zyx, euler_frame::intrinsic));
    CHECK(from_blender_euler(vec3d{0.3, -0.7, 1.9}) == from_euler(a, euler_order::xyz, euler_frame::extrinsic));
    const double k = 3.14159265358979323846 / 180;
    CHECK(rotation_error_ulps(from_unity_euler_deg(vec3d{-40.25, 17.5, 108.75}),
                              ref(from_euler(euler_angles<double>{108.75 * k, -40.25 * k, 17.5 * k},
                                             conventions::unity_zxy))) <= 2 * from_euler_ulps);
}
