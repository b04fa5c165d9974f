// SPDX-License-Identifier: MIT
// Rotation vectors and canonical() (rotation.hpp); angular velocity from two orientations,
// rotate_towards and the rotation spline (interpolation.hpp): long double closed forms, round trips
// with the integrators, and finite differences for the spline's continuity.
#include "support/rotation_support.hpp"

#include <hamilton/interpolation.hpp>

#include <vector>

using namespace hamilton;
using namespace hamilton::test;

namespace {

using L = long double;

/// (sin(θ/2) v/θ, cos(θ/2)) in long double: the closed form of from_rotation_vector.
template <class T>
quat<L> ref_from_rotvec(const vec3<T>& v) {
    const vec3<L> w(v);
    const L th = std::sqrt(w.x * w.x + w.y * w.y + w.z * w.z);
    if (th == 0) return {};
    const L s = std::sin(th / 2) / th;
    return {w.x * s, w.y * s, w.z * s, std::cos(th / 2)};
}

/// 2 atan2(|v|, w) v / |v| of the w >= 0 sign, in long double.
template <class T>
vec3<L> ref_to_rotvec(const quat<T>& q) {
    quat<L> p(q);
    if (p.w < 0) p = -p;
    const L s = std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z);
    if (s == 0) return {};
    const L k = 2 * std::atan2(s, p.w) / s;
    return {p.x * k, p.y * k, p.z * k};
}

/// Equal component by component including the sign of zero (long double has padding: no memcmp).
/// Not support.hpp's same_bits: std::signbit and std::isnan, which -ffast-math folds (so there the
/// sign of a zero is not compared; with same_bits, canonical(-q) differs from canonical(q) in it).
template <class T>
bool same_value_and_sign(T a, T b) {
    return (a == b && std::signbit(a) == std::signbit(b)) || (std::isnan(a) && std::isnan(b));
}
template <class T>
bool bitwise_equal(const quat<T>& a, const quat<T>& b) {
    return same_value_and_sign(a.x, b.x) && same_value_and_sign(a.y, b.y) && same_value_and_sign(a.z, b.z) &&
           same_value_and_sign(a.w, b.w);
}
template <class T>
bool bitwise_equal(const vec3<T>& a, const vec3<T>& b) {
    return same_value_and_sign(a.x, b.x) && same_value_and_sign(a.y, b.y) && same_value_and_sign(a.z, b.z);
}

template <class T>
vec3<T> random_axis_of(rng& g) {
    return normalize(random_direction<T>(g));
}

}  // namespace

TEMPLATE_TEST_CASE("from_rotation_vector matches the closed form at every angle", "[motion][rotvec]",
                   HAMILTON_ALL_REAL_TYPES) {
    using T = TestType;
    rng g(101);
    worst_error worst;
    for (int i = 0; i < 2000; ++i) {
        // |v| = 10^u, u in [-10, 0.7] (up to about 5 rad), plus angles just under π.
        const L mag = i % 4 == 3 ? detail::pi<L> - std::pow(10.0L, uniform<L>(g, -6, -1))
                                 : std::pow(10.0L, uniform<L>(g, -10, 0.7L));
        const vec3<T> v(vec3<L>(random_axis_of<L>(g)) * mag);
        worst.add(error_ulps(from_rotation_vector(v), ref_from_rotvec(v)), v);
    }
    HAMILTON_CHECK_WORST(worst, 4);
    CHECK(from_rotation_vector(vec3<T>{}) == quat<T>{});
    // Tiny angles: the vector part is v / 2 to full relative precision (no 0/0, no acos).
    const vec3<T> tiny{T(3e-9), T(-4e-9), T(1.2e-8)};
    const quat<T> q = from_rotation_vector(tiny);
    CHECK(error_ulps(q.x, ref_from_rotvec(tiny).x) <= 1);
    CHECK(error_ulps(q.z, ref_from_rotvec(tiny).z) <= 1);
    CHECK(error_ulps(q.w, ref_from_rotvec(tiny).w) <= 0.5);
}

// q · 2^e, exact (no division, which fast math would turn into a product with an overflowing 1/s).
inline quat<long double> ldexp(const quat<long double>& q, int e) {
    return {std::ldexp(q.x, e), std::ldexp(q.y, e), std::ldexp(q.z, e), std::ldexp(q.w, e)};
}

TEMPLATE_TEST_CASE("to_rotation_vector matches the closed form, angle in [0, pi]", "[motion][rotvec]",
                   HAMILTON_ALL_REAL_TYPES) {
    using T = TestType;
    rng g(102);
    worst_error worst, worst_small;
    for (int i = 0; i < 2000; ++i) {
        const quat<T> q = random_unit<T>(g);
        const vec3<T> r = to_rotation_vector(q);
        worst.add(error_ulps(r, ref_to_rotvec(q)), q);
        CHECK(length(r) <= detail::pi<T> * (T(1) + 4 * eps<T>));
        // q and -q: bitwise the same vector.
        const vec3<T> rn = to_rotation_vector(-q);
        CHECK(bitwise_equal(r, rn));
        // Rotations by 1e-10 .. 1e-3 rad, built in long double: relative precision of the vector.
        const L a = std::pow(10.0L, uniform<L>(g, -10, -3));
        const quat<T> small(from_axis_angle(vec3<L>(random_axis_of<L>(g)), a));
        worst_small.add(error_ulps(to_rotation_vector(small), ref_to_rotvec(small)), small);
    }
    HAMILTON_CHECK_WORST(worst, 4);
    HAMILTON_CHECK_WORST(worst_small, 3);
    // Near π: the vector's length is within a few ulps of the angle, w < 0 handled by -q.
    for (L d : {L(1e-3), L(1e-6), L(1e-9)}) {
        const quat<T> q(from_axis_angle(vec3<L>{0, 0.6L, 0.8L}, detail::pi<L> - d));
        CHECK(error_ulps(length(to_rotation_vector(q)), detail::pi<L> - d) <= 2);
        CHECK(error_ulps(length(to_rotation_vector(-q)), detail::pi<L> - d) <= 2);
    }
    // Half turn (w = 0): along canonical's positive first component.
    CHECK(to_rotation_vector(quat<T>{T(-1), T(0), T(0), T(0)}) == vec3<T>{detail::pi<T>, T(0), T(0)});
    // Scale cancels, huge and tiny quaternions included.
    const quat<T> q = from_axis_angle(vec3<T>{1, 2, 3}, T(0.7));
    const vec3<T> r = to_rotation_vector(q);
    for (T s : {T(1e-30), T(1e30), std::numeric_limits<T>::max() / 2, std::numeric_limits<T>::denorm_min() * 1024}) {
        if (daz_v<T> && s < std::numeric_limits<T>::min())  // fast math, DAZ: q s reads as zero
            CHECK(to_rotation_vector(q * s) == vec3<T>{});
        else
            CHECK(error_ulps(to_rotation_vector(q * s), ref_to_rotvec(ldexp(quat<L>(q * s), -std::ilogb(s)))) <= 4);
    }
    CHECK(error_ulps(r, ref_to_rotvec(q)) <= 4);
}

TEMPLATE_TEST_CASE("rotation vectors round-trip", "[motion][rotvec]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(103);
    for (int i = 0; i < 500; ++i) {
        const quat<T> q = random_unit<T>(g);
        CHECK(rotation_distance(from_rotation_vector(to_rotation_vector(q)), q) <= 8 * eps<T>);
        const vec3<T> v = random_vec3<T>(g, T(1));  // |v| <= sqrt(3) < π: a principal vector
        CHECK(error_ulps(to_rotation_vector(from_rotation_vector(v)), ref(v)) <= 8);
    }
    // A vector longer than π wraps to the equivalent one of length 2π - |v|, opposite direction.
    const vec3<T> far{T(0), T(0), T(4)};
    const vec3<T> back = to_rotation_vector(from_rotation_vector(far));
    CHECK(error_ulps(back, vec3<L>{0, 0, 4 - 2 * detail::pi<L>}) <= 8);
}

TEMPLATE_TEST_CASE("canonical: w >= 0, the stated rule at w = 0, bitwise sign invariance", "[motion][canonical]",
                   HAMILTON_ALL_REAL_TYPES) {
    using T = TestType;
    using Q = quat<T>;
    const T nz = -T(0);
    CHECK(canonical(Q{1, 2, 3, 4}) == Q{1, 2, 3, 4});
    CHECK(canonical(Q{1, 2, 3, -4}) == Q{-1, -2, -3, 4});
    CHECK(canonical(Q{-1, 2, 3, 0}) == Q{1, -2, -3, 0});
    CHECK(canonical(Q{0, -2, 3, 0}) == Q{0, 2, -3, 0});
    CHECK(canonical(Q{0, 0, -3, 0}) == Q{0, 0, 3, 0});
    CHECK(canonical(Q{nz, nz, -3, nz}) == Q{0, 0, 3, 0});
    CHECK(std::signbit(canonical(Q{nz, nz, -3, nz}).w) == false);  // -q of -0 is +0
    // -0 counts as w >= 0: kept. Fast math (-fno-signed-zeros) does not keep the sign of a zero; q is
    // still kept rather than negated there.
    if (HAMILTON_TEST_FAST_MATH) CHECK(canonical(Q{1, 0, 0, nz}) == Q{1, 0, 0, 0});
    else CHECK(std::signbit(canonical(Q{1, 0, 0, nz}).w) == true);
    STATIC_REQUIRE(canonical(Q{1, 2, 3, -4}) == Q{-1, -2, -3, 4});
    rng g(104);
    for (int i = 0; i < 200; ++i) {
        Q q = random_unit<T>(g);
        if (i % 3 == 0) q.w = i % 2 ? T(0) : nz;
        if (i % 5 == 0) q.x = nz;
        const Q c = canonical(q);
        CHECK(c.w >= T(0));
        CHECK(bitwise_equal(c, canonical(-q)));
        CHECK((bitwise_equal(c, q) || bitwise_equal(c, -q)));
    }
    CHECK(all_nan(canonical(Q{nan_v<T>, 0, 0, 1})));
    CHECK(canonical(Q{0, 0, 0, 0}) == Q{0, 0, 0, 0});
}

TEMPLATE_TEST_CASE("world/local angular velocity invert the integrators", "[motion][velocity]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(105);
    worst_error world, local, world_back;
    for (int i = 0; i < 1000; ++i) {
        const quat<T> q0 = random_unit<T>(g);
        const T dt = uniform<T>(g, T(-0.5), T(0.5));
        if (dt == T(0)) continue;
        // |ω dt| < π: the integrated arc is the shortest one, so the velocity comes back.
        vec3<T> omega;
        do omega = random_vec3<T>(g, T(5)); while (length(omega) * std::fabs(dt) >= T(3));
        const quat<T> qw = integrate_world_angular_velocity(q0, omega, dt);
        const quat<T> ql = integrate_local_angular_velocity(q0, omega, dt);
        // The velocity recovered, in ulps of |ω| scaled by 1/|ω dt| conditioning: compare ω dt.
        const vec3<T> w = world_angular_velocity(q0, qw, dt), l = local_angular_velocity(q0, ql, dt);
        world.add(static_cast<double>(length(vec3<L>(w) * L(dt) - vec3<L>(omega) * L(dt)) / eps<T>), q0);
        local.add(static_cast<double>(length(vec3<L>(l) * L(dt) - vec3<L>(omega) * L(dt)) / eps<T>), q0);
        // And the other way: integrating the recovered velocity lands on q1.
        const quat<T> q1 = random_unit<T>(g);
        const vec3<T> v = world_angular_velocity(q0, q1, dt);
        world_back.add(static_cast<double>(rotation_distance(integrate_world_angular_velocity(q0, v, dt), q1) / eps<T>), q1);
        CHECK(rotation_distance(integrate_local_angular_velocity(q0, local_angular_velocity(q0, q1, dt), dt), q1) <=
              16 * eps<T>);
        // local = rotate(q0^-1, world).
        const vec3<T> lw = rotate(conjugate(q0), v);
        CHECK(length(vec3<L>(local_angular_velocity(q0, q1, dt)) - vec3<L>(lw)) * std::fabs(dt) <= 16 * eps<T>);
        // Shortest arc: |ω dt| <= π.
        CHECK(length(v) * std::fabs(dt) <= detail::pi<T> * (1 + 4 * eps<T>));
    }
    // Errors in absolute ε of the rotation vector ω dt (unit quaternions rounded to T carry ~ε).
    HAMILTON_CHECK_WORSTS(16, world, local, world_back);
    // Defined degenerate results.
    const quat<T> q = from_axis_angle(vec3<T>{1, 2, 3}, T(0.4));
    CHECK(world_angular_velocity(q, q, T(0.1)) == vec3<T>{});
    CHECK(local_angular_velocity(q, q, T(0.1)) == vec3<T>{});
    CHECK(world_angular_velocity(q, -q, T(0.1)) == vec3<T>{});
    CHECK(local_angular_velocity(q, -q, T(0.1)) == vec3<T>{});
    // Nearly -q0 (one ulp off): zero to rounding.
    const quat<T> near_neg{-q.x, -q.y, -q.z, std::nextafter(-q.w, T(0))};
    CHECK(length(world_angular_velocity(q, near_neg, T(0.1))) <= 4 * eps<T> / T(0.1));
    CHECK(world_angular_velocity(q, quat<T>{}, T(0)) == vec3<T>{});
    CHECK(local_angular_velocity(q, quat<T>{}, T(0)) == vec3<T>{});
    // A quarter turn about z in 2 s is 0.25 π rad/s about z, in both frames when q0 = identity.
    const vec3<T> wz = world_angular_velocity(quat<T>{}, from_axis_angle(vec3<T>{0, 0, 1}, detail::pi<T> / 2), T(2));
    CHECK(error_ulps(wz, vec3<L>{0, 0, detail::pi<L> / 4}) <= 4);
}

TEMPLATE_TEST_CASE("rotate_towards: bounded step, exact arrival, negative steps turn away", "[motion][towards]",
                   HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(106);
    for (int i = 0; i < 500; ++i) {
        const quat<T> a = random_unit<T>(g), b = random_unit<T>(g);
        const T angle = angle_between(a, b);
        const T step = uniform<T>(g, T(0), T(3.2));
        const quat<T> r = rotate_towards(a, b, step);
        if (step >= angle) {
            CHECK(bitwise_equal(r, b));
        } else {
            // Moved by step toward b, along the arc: the remaining angle is angle - step.
            CHECK(std::fabs(static_cast<L>(angle_between(a, r)) - step) <= 16 * eps<T>);
            CHECK(std::fabs(static_cast<L>(angle_between(r, b)) - (angle - step)) <= 16 * eps<T>);
        }
        // Negative: away from b by |step|, but never beyond π from b.
        const quat<T> away = rotate_towards(a, b, -step);
        const L want = std::min<L>(static_cast<L>(angle) + step, detail::pi<L>);
        CHECK(std::fabs(static_cast<L>(angle_between(away, b)) - want) <= 64 * eps<T>);
    }
    const quat<T> q = from_axis_angle(vec3<T>{0, 1, 0}, T(1));
    CHECK(bitwise_equal(rotate_towards(q, q, T(-1)), q));
    CHECK(bitwise_equal(rotate_towards(quat<T>{}, -q, T(1) + T(1e-3)), -q));  // `to` as given, sign kept
    CHECK(bitwise_equal(rotate_towards(quat<T>{}, q, inf_v<T>), q));
    CHECK(rotate_towards(quat<T>{}, q, T(0)) == quat<T>{});
    CHECK(std::fabs(angle_between(rotate_towards(quat<T>{}, q, -inf_v<T>), q) - detail::pi<T>) <= 16 * eps<T>);
    CHECK(all_nan(rotate_towards(quat<T>{}, q, nan_v<T>)));
}

namespace {

/// The world angular velocity of a curve f at t, from the one-sided difference over [t, t + h]
/// (h > 0) or [t + h, t] (h < 0), in long double from the T results.
template <class T, class F>
vec3<L> fd_velocity(F f, T t, T h) {
    const quat<L> a(f(t)), b(f(t + h));
    return world_angular_velocity(normalize(h > 0 ? a : b), normalize(h > 0 ? b : a), static_cast<L>(std::fabs(h)));
}

}  // namespace

TEMPLATE_TEST_CASE("rotation spline: through keys, C1 in angular velocity at uneven keys", "[motion][spline]",
                   HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(107);
    for (int trial = 0; trial < 20; ++trial) {
        constexpr std::size_t n = 7;
        quat<T> keys[n];
        T times[n];
        T t = 0;
        for (std::size_t i = 0; i < n; ++i) {
            // Neighbouring keys up to ~1.5 rad apart, durations 0.05 .. 2 s.
            keys[i] = i == 0 ? random_unit<T>(g)
                             : normalize(keys[i - 1] * from_rotation_vector(random_vec3<T>(g, T(0.9))));
            if (trial % 2 && i % 2) keys[i] = -keys[i];  // signs do not matter
            times[i] = t;
            t += uniform<T>(g, T(0.05), T(2));
        }
        auto f = [&](T x) { return rotation_spline(keys, times, n, x); };
        for (std::size_t i = 0; i < n; ++i) CHECK(bitwise_equal(f(times[i]), keys[i]));
        // Velocity from both sides of each inner key by one-sided differences at two step sizes; the
        // difference error is O(h |α|), so compare the Richardson extrapolation of each side.
        const T h = std::is_same_v<T, float> ? T(2e-3) : T(1e-5);
        for (std::size_t i = 1; i + 1 < n; ++i) {
            const vec3<L> l1 = fd_velocity<T>(f, times[i], -h), l2 = fd_velocity<T>(f, times[i], -2 * h);
            const vec3<L> r1 = fd_velocity<T>(f, times[i], h), r2 = fd_velocity<T>(f, times[i], 2 * h);
            const vec3<L> left = l1 * L(2) - l2, right = r1 * L(2) - r2;
            const L scale = std::max<L>(1, length(left));
            INFO("trial " << trial << " key " << i);
            // float: rounding of the orientations (ε / h) dominates; double: O(h²) truncation.
            CHECK(length(left - right) <= (std::is_same_v<T, float> ? 0.02L : 1e-6L) * scale);
        }
        // A kink detector that can fail: the plain slerp path between the same keys has a velocity jump.
        auto p = [&](T x) {
            std::size_t i = 0;
            while (i + 2 < n && x >= times[i + 1]) ++i;
            return slerp(keys[i], keys[i + 1], (x - times[i]) / (times[i + 1] - times[i]));
        };
        const vec3<L> pl = fd_velocity<T>(p, times[3], -h), pr = fd_velocity<T>(p, times[3], h);
        CHECK(length(pl - pr) > 0.05L);
    }
}

TEMPLATE_TEST_CASE("rotation spline: constant speed on one arc is slerp at any times", "[motion][spline]",
                   HAMILTON_REAL_TYPES) {
    using T = TestType;
    const vec3<T> axis = normalize(vec3<T>{1, -2, 2});
    const T speed = T(0.8);
    const T times[5] = {T(0), T(0.3), T(1.5), T(1.6), T(3)};
    quat<T> keys[5];
    for (int i = 0; i < 5; ++i) keys[i] = from_axis_angle(axis, speed * times[i]);
    for (int k = 0; k <= 60; ++k) {
        const T t = T(3) * static_cast<T>(k) / T(60);
        const quat<L> want = from_axis_angle(vec3<L>(axis), static_cast<L>(speed) * static_cast<L>(t));
        CHECK(rotation_distance(rotation_spline(keys, times, 5, t), want) <= 32 * eps<T>);
    }
    // Uniform times, two keys: the spline is the slerp between them.
    const T t2[2] = {T(0), T(1)};
    const quat<T> k2[2] = {quat<T>{}, from_axis_angle(vec3<T>{0, 0, 1}, T(2))};
    CHECK(rotation_distance(rotation_spline(k2, t2, 2, T(0.25)), slerp(k2[0], k2[1], T(0.25))) <= 8 * eps<T>);
    // Degenerate counts and times.
    CHECK(rotation_spline(k2, t2, 0, T(0.5)) == quat<T>{});
    CHECK(rotation_spline(k2, t2, 1, T(0.5)) == k2[0]);
    CHECK(rotation_spline(k2, t2, 2, T(-1)) == k2[0]);
    CHECK(rotation_spline(k2, t2, 2, T(7)) == k2[1]);
    CHECK(all_nan(rotation_spline(k2, t2, 2, nan_v<T>)));
    const T same[2] = {T(1), T(1)};
    CHECK(rotation_spline_segment(k2[0], T(1), k2[0], T(1), k2[1], T(1), k2[1], T(1), T(1)) == k2[0]);
    CHECK(rotation_spline(k2, same, 2, T(1)) == k2[0]);
}
