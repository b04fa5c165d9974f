// SPDX-License-Identifier: MIT
// dualquat.hpp against independent references: 4×4 matrix algebra in long double (textbook rotation
// matrices, composed and applied to points), the closed forms of a screw motion (rotate about a line
// through c, slide along it), and GLM 0.9.9.8's gtx/dual_quaternion where it has the operation. Where
// GLM is wrong a test CHECKs GLM's answer and ours against the reference.
#define GLM_ENABLE_EXPERIMENTAL
#include "support/rotation_support.hpp"

#include <hamilton/dualquat.hpp>

// gtx/dual_quaternion.inl calls length2 without including the header that declares it.
#include <glm/gtx/norm.hpp>
#include <glm/gtx/dual_quaternion.hpp>

#include <array>
#include <vector>

using namespace hamilton;
using namespace hamilton::test;
using L = long double;

namespace {

constexpr int n_random = 2000;

// ---------------------------------------------------------------------------------------------
// The long double reference: a rigid 4×4 matrix (row-major here, independent of mat4) from a
// quaternion by the textbook formula of q / |q|, products, and points.
using lmat = std::array<std::array<L, 4>, 4>;

template <class T>
lmat ref_rigid(const quat<T>& q_in, const vec3<T>& t) {
    const L n = std::sqrt((L)q_in.x * q_in.x + (L)q_in.y * q_in.y + (L)q_in.z * q_in.z + (L)q_in.w * q_in.w);
    const L x = q_in.x / n, y = q_in.y / n, z = q_in.z / n, w = q_in.w / n;
    return {{{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y), (L)t.x},
             {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x), (L)t.y},
             {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y), (L)t.z},
             {0, 0, 0, 1}}};
}
lmat mul(const lmat& a, const lmat& b) {
    lmat r{};
    for (std::size_t i = 0; i < 4; ++i)
        for (std::size_t j = 0; j < 4; ++j)
            for (std::size_t k = 0; k < 4; ++k) r[i][j] += a[i][k] * b[k][j];
    return r;
}
template <class T>
vec3<L> apply_ref(const lmat& m, const vec3<T>& p) {
    const L v[3] = {(L)p.x, (L)p.y, (L)p.z};
    L o[3];
    for (std::size_t i = 0; i < 3; ++i) o[i] = m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2] + m[i][3];
    return {o[0], o[1], o[2]};
}
/// max entry difference between our mat4 and the reference, over the largest reference entry.
template <class T>
double error_ulps(const mat4<T>& got, const lmat& want) {
    L d = 0, mag = 0;
    for (std::size_t i = 0; i < 4; ++i)
        for (std::size_t j = 0; j < 4; ++j) {
            d = std::max(d, std::fabs((L)got(i, j) - want[i][j]));
            mag = std::max(mag, std::fabs(want[i][j]));
        }
    return static_cast<double>(d / (mag * (L)eps<T>));
}
/// A point error in ulps of a stated scale (|p| + |t| for a moved point).
template <class T>
double point_ulps(const vec3<T>& got, const vec3<L>& want, L scale) {
    return error_ulps_of(quat<T>(got, T(0)), quat<L>(want, L(0)), scale);
}
template <class T>
L mag(const vec3<T>& v) {
    return length(vec3<L>(v));
}

template <class T>
dualquat<T> random_motion(rng& g, T reach = T(10)) {
    return from_rotation_translation(random_unit<T>(g), random_vec3<T>(g, reach));
}

/// The reference of a screw: x -> c + R(x - c) + pitch axis, R the rotation by angle about axis
/// (Rodrigues' formula), c a point on the line.
vec3<L> ref_screw_point(const vec3<L>& unit_axis, L angle, L pitch, const vec3<L>& c, const vec3<L>& x) {
    const vec3<L> v = x - c;
    const vec3<L> rv = v * std::cos(angle) + cross(unit_axis, v) * std::sin(angle) +
                       unit_axis * (dot(unit_axis, v) * (1 - std::cos(angle)));
    return c + rv + unit_axis * pitch;
}

// The GLM bridge for dual quaternions: named fields only.
template <class T>
glm::tdualquat<T, glm::defaultp> to_glm_dq(const dualquat<T>& d) {
    glm::tdualquat<T, glm::defaultp> g;
    g.real = to_glm(d.real);
    g.dual = to_glm(d.dual);
    return g;
}
template <class T>
dualquat<T> from_glm_dq(const glm::tdualquat<T, glm::defaultp>& g) {
    return {from_glm(g.real), from_glm(g.dual)};
}

// Per-operation tolerances in ulps of the stated magnitude (|p| + |t| for points, the largest entry
// for matrices): about 1.5 times the largest error measured over these seeded inputs with g++ 12
// -O2 (float and double), as stated per line.
struct dq_ulps {
    static constexpr double point = 6;    // transform_point, transform_vector, translation: measured 3.8
    static constexpr double matrix = 4;   // to_mat4, mat3x4_cast, dualquat_cast: measured 1.9
    static constexpr double compose = 6;  // a * b then transform_point, inverse round trip: measured 3.6
    static constexpr double screw = 6;    // from_screw/to_screw, sclerp: measured 2.6
};

}  // namespace

// ---------------------------------------------------------------------------------------------
// Construction and parts

TEMPLATE_TEST_CASE("dualquat: default is the identity, the parts of from_rotation_translation", "[dualquat]",
                   HAMILTON_REAL_TYPES) {
    using T = TestType;
    const dualquat<T> id;
    CHECK(id.real == quat<T>{});
    CHECK(id.dual == quat<T>(0, 0, 0, 0));
    CHECK(transform_point(id, vec3<T>{1, 2, 3}) == vec3<T>{1, 2, 3});
    // Hand-computed: 90° about z, then translate by (1, 2, 3): x -> (1, 3, 3).
    const quat<T> z90 = from_axis_angle(vec3<T>{0, 0, 1}, detail::pi<T> / 2);
    const dualquat<T> m = from_rotation_translation(z90, vec3<T>{1, 2, 3});
    const vec3<T> x = transform_point(m, vec3<T>{1, 0, 0});
    CHECK(point_ulps(x, vec3<L>{1, 3, 3}, 4) <= 4);
    CHECK(point_ulps(transform_vector(m, vec3<T>{1, 0, 0}), vec3<L>{0, 1, 0}, 1) <= 4);
    CHECK(point_ulps(translation(m), vec3<L>{1, 2, 3}, 4) <= 2);
    CHECK(exact_or_recip(rotation(m), normalize(z90)));  // fast math: recip (clang float)
    // A pure translation.
    const dualquat<T> tr = from_translation(vec3<T>{4, -2, 8});
    CHECK(transform_point(tr, vec3<T>{1, 1, 1}) == vec3<T>{5, -1, 9});
    CHECK(translation(tr) == vec3<T>{4, -2, 8});
    // Any non-zero q: normalized inside, so 3q gives the same motion.
    CHECK(from_rotation_translation(z90 * T(3), vec3<T>{1, 2, 3}).real == normalize(z90 * T(3)));
    CHECK(error_ulps(from_rotation_translation(z90 * T(3), vec3<T>{1, 2, 3}).dual, ref(m.dual)) <= 4);
}

TEMPLATE_TEST_CASE("dualquat: transform_point, translation and to_mat4 against long double matrices", "[dualquat][random]",
                   HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(7001);
    worst_error w_point, w_trans, w_mat, w_rot;
    for (int i = 0; i < n_random; ++i) {
        const quat<T> q = random_unit<T>(g);
        const vec3<T> t = random_vec3<T>(g, T(100)), p = random_vec3<T>(g, T(10));
        const dualquat<T> dq = from_rotation_translation(q, t);
        const lmat m = ref_rigid(q, t);
        w_point.add(point_ulps(transform_point(dq, p), apply_ref(m, p), mag(p) + mag(t)), q);
        w_trans.add(point_ulps(translation(dq), vec3<L>(t), mag(t)), q);
        w_mat.add(error_ulps(to_mat4(dq), m), q);
        // The rotation's to_mat4, bit for bit (within an ulp under fast math: two inlining contexts).
        CHECK_THAT(to_mat4(dq), is_exactly(mat4<T>(to_mat3(dq.real), translation(dq))));
        w_rot.add(point_ulps(transform_vector(dq, p), apply_ref(ref_rigid(q, vec3<T>{}), p), mag(p)), q);
    }
    HAMILTON_CHECK_WORSTS(dq_ulps::point, w_point, w_trans, w_rot);
    HAMILTON_CHECK_WORST(w_mat, dq_ulps::matrix);
}

TEMPLATE_TEST_CASE("dualquat: a * b applies b first (matrix composition M(a) M(b))", "[dualquat][random][conventions]",
                   HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(7002);
    worst_error w;
    for (int i = 0; i < n_random; ++i) {
        const quat<T> qa = random_unit<T>(g), qb = random_unit<T>(g);
        const vec3<T> ta = random_vec3<T>(g, T(10)), tb = random_vec3<T>(g, T(10)), p = random_vec3<T>(g, T(10));
        const dualquat<T> a = from_rotation_translation(qa, ta), b = from_rotation_translation(qb, tb);
        const lmat m = mul(ref_rigid(qa, ta), ref_rigid(qb, tb));
        w.add(point_ulps(transform_point(a * b, p), apply_ref(m, p), mag(p) + mag(ta) + mag(tb)), qa);
    }
    HAMILTON_CHECK_WORST(w, dq_ulps::compose);
}

TEMPLATE_TEST_CASE("dualquat: + - scalar * and the three conjugates", "[dualquat]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    const dualquat<T> a{quat<T>{1, 2, 3, 4}, quat<T>{5, 6, 7, 8}}, b{quat<T>{-1, 0, 2, 1}, quat<T>{3, -3, 0, 2}};
    CHECK(a + b == dualquat<T>{quat<T>{0, 2, 5, 5}, quat<T>{8, 3, 7, 10}});
    CHECK(a - b == dualquat<T>{quat<T>{2, 2, 1, 3}, quat<T>{2, 9, 7, 6}});
    CHECK(-a == dualquat<T>{quat<T>{-1, -2, -3, -4}, quat<T>{-5, -6, -7, -8}});
    CHECK(a * T(2) == dualquat<T>{quat<T>{2, 4, 6, 8}, quat<T>{10, 12, 14, 16}});
    CHECK(T(2) * a == a * T(2));
    CHECK(quaternion_conjugate(a) == dualquat<T>{quat<T>{-1, -2, -3, 4}, quat<T>{-5, -6, -7, 8}});
    CHECK(dual_conjugate(a) == dualquat<T>{quat<T>{1, 2, 3, 4}, quat<T>{-5, -6, -7, -8}});
    CHECK(combined_conjugate(a) == dualquat<T>{quat<T>{-1, -2, -3, 4}, quat<T>{5, 6, 7, -8}});
    // For a unit dq: quaternion_conjugate is the inverse, and the sandwich with combined_conjugate
    // moves a point: dq (1 + ε p) combined_conjugate(dq) = 1 + ε p'.
    rng g(7003);
    for (int i = 0; i < 100; ++i) {
        const dualquat<T> m = random_motion<T>(g);
        const vec3<T> p = random_vec3<T>(g, T(10));
        const dualquat<T> pp{quat<T>{}, quat<T>::pure(p)};
        const dualquat<T> s = m * pp * combined_conjugate(m);
        const vec3<T> want = transform_point(m, p);
        const L scale = mag(p) + mag(translation(m));
        CHECK(point_ulps(vec3<T>{s.dual.x, s.dual.y, s.dual.z}, vec3<L>(want), scale) <= dq_ulps::compose);
        CHECK(std::fabs(s.real.w - 1) <= 4 * eps<T>);
        const dualquat<T> e = m * quaternion_conjugate(m);
        CHECK(error_ulps_of(e.real, quat<L>{}, 1) <= 8);
        CHECK(error_ulps_of(e.dual, quat<L>(0, 0, 0, 0), scale) <= 8);
    }
}

TEMPLATE_TEST_CASE("dualquat: inverse, also for a non-unit real part", "[dualquat][random]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(7004);
    worst_error w_unit, w_general;
    for (int i = 0; i < n_random; ++i) {
        const dualquat<T> m = random_motion<T>(g);
        const vec3<T> p = random_vec3<T>(g, T(10));
        const vec3<T> back = transform_point(inverse(m), transform_point(m, p));
        w_unit.add(point_ulps(back, vec3<L>(p), mag(p) + 2 * mag(translation(m))), m.real);
        // A general dual quaternion (any real part, any dual part): inverse(a) * a == 1.
        const dualquat<T> a{random_general<T>(g, 2), random_quat<T>(g, T(10))};
        const dualquat<T> e = inverse(a) * a;
        const L s = length(quat<L>(a.dual)) / length(quat<L>(a.real));
        w_general.add(std::max(error_ulps_of(e.real, quat<L>{}, 1), error_ulps_of(e.dual, quat<L>(0, 0, 0, 0), s)),
                      a.real);
    }
    HAMILTON_CHECK_WORST(w_unit, dq_ulps::compose);
    HAMILTON_CHECK_WORST(w_general, ulps::division);  // measured 3.2
    CHECK(all_nan(inverse(dualquat<T>{quat<T>(0, 0, 0, 0), quat<T>{1, 2, 3, 4}}).real));
}

TEMPLATE_TEST_CASE("dualquat: normalize gives |real| = 1 and real . dual = 0 and keeps the motion", "[dualquat][random]",
                   HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(7005);
    for (int i = 0; i < 500; ++i) {
        const dualquat<T> m = random_motion<T>(g);
        // Scale it and add a dual part along the real part: not a rigid motion until normalized.
        const T k = uniform<T>(g, T(0.1), T(10)), along = uniform<T>(g, T(-5), T(5));
        const dualquat<T> bad{m.real * k, m.dual * k + m.real * along};
        const dualquat<T> n = normalize(bad);
        CHECK(is_unit(n));
        CHECK(std::fabs(length_squared(n.real) - 1) <= 4 * eps<T>);
        CHECK(std::fabs(dot(n.real, n.dual)) <= 16 * eps<T> * std::max<T>(1, length(n.dual)));
        CHECK(point_ulps(translation(n), vec3<L>(translation(m)), mag(translation(m)) + 1) <= dq_ulps::point);
        CHECK(error_ulps(n.real, ref(m.real)) <= 4);
        CHECK_FALSE(is_unit(bad));
    }
    CHECK(normalize(dualquat<T>{quat<T>(0, 0, 0, 0), quat<T>{1, 2, 3, 4}}) == dualquat<T>{});
}

// ---------------------------------------------------------------------------------------------
// Matrices

TEMPLATE_TEST_CASE("dualquat: from_mat4(to_mat4(dq)) is dq up to sign, non-rigid matrices give nullopt", "[dualquat][matrix]",
                   HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(7006);
    for (int i = 0; i < 500; ++i) {
        const dualquat<T> m = random_motion<T>(g);
        const std::optional<dualquat<T>> back = try_from_mat4(to_mat4(m));
        REQUIRE(back);
        CHECK(back->real.w >= 0);
        const dualquat<T> s = dot(back->real, m.real) < 0 ? -*back : *back;
        CHECK(error_ulps(s.real, ref(m.real)) <= 4);
        CHECK(error_ulps_of(s.dual, ref(m.dual), length(ref(m.dual)) + 1) <= dq_ulps::matrix);
    }
    const mat4<T> rigid = to_mat4(from_rotation_translation(from_axis_angle(vec3<T>{1, 1, 0}, T(0.7)), vec3<T>{1, 2, 3}));
    auto with = [&](std::size_t r, std::size_t c, T v) {
        mat4<T> m = rigid;
        m(r, c) = v;
        return m;
    };
    mat4<T> scaled = rigid;
    for (std::size_t r = 0; r < 3; ++r) scaled(r, 0) *= T(2);
    mat4<T> uniform_scaled = rigid;
    for (std::size_t r = 0; r < 3; ++r)
        for (std::size_t c = 0; c < 3; ++c) uniform_scaled(r, c) *= T(1.01);
    mat4<T> reflected = rigid;
    for (std::size_t r = 0; r < 3; ++r) reflected(r, 2) = -reflected(r, 2);
    CHECK(try_from_mat4(rigid));
    CHECK_FALSE(try_from_mat4(scaled));
    CHECK_FALSE(try_from_mat4(uniform_scaled));
    CHECK_FALSE(try_from_mat4(reflected));
    CHECK_FALSE(try_from_mat4(with(0, 1, rigid(0, 1) + T(0.01))));  // shear
    CHECK_FALSE(try_from_mat4(with(3, 0, T(0.001))));                // projective
    CHECK_FALSE(try_from_mat4(with(3, 3, T(2))));
    CHECK_FALSE(try_from_mat4(with(0, 3, inf_v<T>)));
    CHECK_FALSE(try_from_mat4(with(1, 1, nan_v<T>)));
    CHECK_FALSE(try_from_mat4(mat4<T>(mat3<T>{vec3<T>{}, vec3<T>{}, vec3<T>{}})));  // singular
    CHECK(all_nan(from_mat4(scaled).real));
    CHECK(all_nan(from_mat4(scaled).dual));
    // Drift within the default tolerance √ε is accepted, and the answer is a unit dual quaternion.
    const T drift = std::sqrt(eps<T>) / 4;
    const std::optional<dualquat<T>> d = try_from_mat4(with(0, 0, rigid(0, 0) + drift));
    REQUIRE(d);
    CHECK(is_unit(*d));
    // A caller's own tolerance.
    CHECK_FALSE(try_from_mat4(with(0, 0, rigid(0, 0) + drift), eps<T>));
}

// ---------------------------------------------------------------------------------------------
// Screw motion

TEMPLATE_TEST_CASE("dualquat: from_screw against the closed form, and to_screw recovers the screw", "[dualquat][screw][random]",
                   HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(7007);
    worst_error w_point, w_angle, w_pitch, w_axis, w_moment;
    for (int i = 0; i < n_random; ++i) {
        const vec3<T> axis = normalize(random_direction<T>(g));
        const T angle = uniform<T>(g, T(0.01), detail::pi<T> - T(0.01));
        const T pitch = uniform<T>(g, T(-5), T(5));
        const vec3<T> c = random_vec3<T>(g, T(5));
        const vec3<T> moment = cross(c, axis);
        const dualquat<T> dq = from_screw(screw<T>{axis, angle, pitch, moment});
        CHECK(is_unit(dq));
        const vec3<T> p = random_vec3<T>(g, T(5));
        const vec3<L> want = ref_screw_point(vec3<L>(axis), angle, pitch, vec3<L>(c), vec3<L>(p));
        w_point.add(point_ulps(transform_point(dq, p), want, mag(p) + 2 * mag(c) + std::fabs(pitch)), axis);
        const screw<T> s = to_screw(dq);
        w_angle.add(error_ulps(s.angle, (L)angle), axis);
        w_pitch.add(error_ulps_of(quat<T>(0, 0, 0, s.pitch), quat<L>(0, 0, 0, pitch), std::fabs(pitch) + 2 * mag(c)), axis);
        w_axis.add(point_ulps(s.axis, vec3<L>(axis), 1), axis);
        // The moment is c' × axis for the point c' of the line nearest the origin: the same line.
        const vec3<L> m_ref = cross(vec3<L>(c), vec3<L>(axis));
        w_moment.add(point_ulps(s.moment, m_ref, mag(c) / std::sin((L)angle / 2)), axis);
    }
    HAMILTON_CHECK_WORSTS(dq_ulps::screw, w_point, w_angle, w_pitch, w_axis, w_moment);
}

TEMPLATE_TEST_CASE("dualquat: to_screw of a pure translation, the identity, a half turn and -dq", "[dualquat][screw]",
                   HAMILTON_REAL_TYPES) {
    using T = TestType;
    const screw<T> id = to_screw(dualquat<T>{});
    CHECK(id.axis == vec3<T>{1, 0, 0});
    CHECK(id.angle == 0);
    CHECK(id.pitch == 0);
    CHECK(id.moment == vec3<T>{});
    const screw<T> tr = to_screw(from_translation(vec3<T>{0, 3, 4}));
    CHECK(point_ulps(tr.axis, vec3<L>{0, 0.6L, 0.8L}, 1) <= 2);
    CHECK(tr.angle == 0);
    CHECK(tr.pitch == 5);
    CHECK(tr.moment == vec3<T>{});
    // Half turn about the z line through (1, 0, 0), sliding 2: x -> (2 - x, -y, z + 2).
    const dualquat<T> h = from_screw(screw<T>{vec3<T>{0, 0, 1}, detail::pi<T>, T(2), vec3<T>{0, -1, 0}});
    CHECK(point_ulps(transform_point(h, vec3<T>{0, 0, 0}), vec3<L>{2, 0, 2}, 4) <= 8);
    const screw<T> hs = to_screw(-h);  // the other sign of the same motion
    CHECK(std::fabs(hs.angle - detail::pi<T>) <= 4 * eps<T>);
    CHECK(std::fabs(hs.pitch - T(2) * hs.axis.z) <= 8 * eps<T>);
    CHECK(point_ulps(hs.moment, vec3<L>(vec3<T>{0, -1, 0} * hs.axis.z), 1) <= 8);
    // NaN in, NaN out.
    CHECK(hamilton::test::is_nan(to_screw(dualquat<T>{quat<T>{nan_v<T>, 0, 0, 1}, quat<T>(0, 0, 0, 0)}).angle));
}

TEMPLATE_TEST_CASE("dualquat: sclerp follows the screw at constant velocity (closed form)", "[dualquat][sclerp][random]",
                   HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(7008);
    worst_error w;
    // Relative screws: general, tiny angles with a translation across the axis, zero angle (a pure
    // translation), and near a half turn. The angle is rounded to T; where the rounded angle exceeds
    // π (float's π is above π) the shortest path is the same screw the other way round: about -axis
    // by 2π - angle, pitch -pitch. (An exact half turn has two shortest paths: the next test.)
    const L angles[] = {1.0L, 1e-3L, 1e-7L, 0, detail::pi<L> - 1e-3L, detail::pi<L> - 1e-6L};
    for (int i = 0; i < n_random; ++i) {
        const T angle = angles[i % 6] == 1 ? uniform<T>(g, T(0), T(3)) : static_cast<T>(angles[i % 6]);
        const vec3<T> axis = normalize(random_direction<T>(g));
        const T pitch = uniform<T>(g, T(-5), T(5));
        const vec3<T> c = random_vec3<T>(g, T(5));
        const dualquat<T> a = random_motion<T>(g);
        const dualquat<T> delta = from_screw(screw<T>{axis, angle, pitch, cross(c, axis)});
        const dualquat<T> b = a * delta;
        const T t = uniform<T>(g, T(0), T(1));
        const dualquat<T> m = sclerp(a, b, t);
        CHECK(is_unit(m));
        // The reference: a's motion after the screw by t angle, t pitch about the same line, in L.
        const bool reverse = (L)angle > detail::pi<L>;
        const vec3<L> ax = reverse ? -vec3<L>(axis) : vec3<L>(axis);
        const L ang = reverse ? 2 * detail::pi<L> - (L)angle : (L)angle, pt = reverse ? -(L)pitch : (L)pitch;
        const vec3<T> p = random_vec3<T>(g, T(5));
        const vec3<L> moved = ref_screw_point(ax, (L)t * ang, (L)t * pt, vec3<L>(c), vec3<L>(p));
        const vec3<L> want = apply_ref(ref_rigid(a.real, translation(a)), moved);
        w.add(point_ulps(transform_point(m, p), want, mag(p) + 2 * mag(c) + std::fabs(pitch) + mag(translation(a))), a.real);
    }
    HAMILTON_CHECK_WORST(w, dq_ulps::screw);
}

TEMPLATE_TEST_CASE("dualquat: sclerp through an exact half turn takes one of the two shortest paths", "[dualquat][sclerp]",
                   HAMILTON_REAL_TYPES) {
    using T = TestType;
    // b = a half turn about the z line through (1, 0, 0), sliding 2 along it: real.w == 0 exactly.
    const dualquat<T> a;
    const dualquat<T> b = from_rotation_translation(quat<T>{0, 0, 1, 0}, vec3<T>{2, 0, 2});
    REQUIRE(is_unit(b));
    const screw<T> s = to_screw(b);
    CHECK(s.angle == detail::pi<T>);
    const vec3<T> p{3, 0, 0};
    for (T t : {T(0.25), T(0.5), T(0.75)}) {
        const dualquat<T> m = sclerp(a, b, t);
        CHECK(is_unit(m));
        const vec3<T> got = transform_point(m, p);
        // Either way round the line: the angle t π about ±z through the line, sliding t pitch.
        const vec3<L> c = vec3<L>(cross(s.axis, s.moment));  // the nearest point of the line
        const vec3<L> up = ref_screw_point(vec3<L>(s.axis), t * detail::pi<L>, t * (L)s.pitch, c, vec3<L>(p));
        const vec3<L> down = ref_screw_point(-vec3<L>(s.axis), t * detail::pi<L>, -t * (L)s.pitch, c, vec3<L>(p));
        CHECK(std::min(point_ulps(got, up, 4), point_ulps(got, down, 4)) <= dq_ulps::screw);
    }
}

TEMPLATE_TEST_CASE("dualquat: sclerp end points, shortest path, pure translation", "[dualquat][sclerp]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(7009);
    for (int i = 0; i < 200; ++i) {
        const dualquat<T> a = random_motion<T>(g), b = random_motion<T>(g);
        CHECK_THAT(sclerp(a, b, T(0)), is_exactly(normalize(a), 4));  // exact in IEEE builds; 4 ulps, fast math
        const dualquat<T> e = sclerp(a, b, T(1));
        const dualquat<T> bb = dot(e.real, b.real) < 0 ? -b : b;
        CHECK(error_ulps(e.real, ref(bb.real)) <= 8);
        CHECK(error_ulps_of(e.dual, ref(bb.dual), length(ref(bb.dual)) + 1) <= 32);
        // -b is the same motion: the same path.
        const dualquat<T> m1 = sclerp(a, b, T(0.3)), m2 = sclerp(a, -b, T(0.3));
        CHECK(m1 == m2);
        // The relative rotation never exceeds π.
        CHECK(to_screw(quaternion_conjugate(a) * m1).angle <= detail::pi<T> * T(0.3) + 4 * eps<T>);
    }
    // Pure translation: linear in t, exactly (fast math: within an ulp, its reciprocals and
    // reassociated sums).
    const dualquat<T> ta = from_translation(vec3<T>{0, 0, 0}), tb = from_translation(vec3<T>{4, 8, -2});
    CHECK(exact_or_recip(translation(sclerp(ta, tb, T(0.25))), vec3<T>{1, 2, T(-0.5)}));
    CHECK(exact_or_recip(sclerp(ta, tb, T(0.25)).real, quat<T>{}));
    // Equal end points: constant.
    const dualquat<T> a = random_motion<T>(g);
    CHECK(error_ulps(sclerp(a, a, T(0.5)).real, ref(a.real)) <= 4);
}

// ---------------------------------------------------------------------------------------------
// Skinning

TEMPLATE_TEST_CASE("dualquat: blend is Kavan's DLB with sign alignment, degenerate inputs defined", "[dualquat][blend]",
                   HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(7010);
    for (int i = 0; i < 200; ++i) {
        const dualquat<T> a = random_motion<T>(g), b = random_motion<T>(g);
        const dualquat<T> pair[2] = {a, b}, flipped[2] = {a, -b};
        const T w[2] = {T(0.3), T(0.7)};
        const dualquat<T> m = blend(pair, w, 2);
        CHECK(is_unit(m));
        const dualquat<T> mf = blend(flipped, w, 2);
        if (HAMILTON_TEST_FAST_MATH) {
            // Fast math: the two calls are inlined and reassociated differently, so the same blend
            // comes out within an ulp or two, not bit for bit.
            CHECK(error_ulps(mf.real, ref(m.real)) <= 2);
            CHECK(error_ulps_of(mf.dual, ref(m.dual), length(ref(m.dual)) + 1) <= 2);
        } else {
            CHECK(m == mf);
        }
        // The reference: normalize((1 - t) a + t b'), b' in a's hemisphere, in long double.
        const L s = dot(quat<L>(a.real), quat<L>(b.real)) < 0 ? -1 : 1;
        const quat<L> r = quat<L>(a.real) * 0.3L + quat<L>(b.real) * (0.7L * s);
        const quat<L> d = quat<L>(a.dual) * 0.3L + quat<L>(b.dual) * (0.7L * s);
        const L n = length(r);
        const quat<L> rn = r / n, dn0 = d / n;
        const quat<L> dn = dn0 - rn * dot(rn, dn0);
        CHECK(error_ulps(m.real, rn) <= 4);
        CHECK(error_ulps_of(m.dual, dn, length(dn) + 1) <= 16);
        const T one[2] = {1, 0};
        CHECK(error_ulps(blend(pair, one, 2).real, ref(a.real)) <= 2);
    }
    // A single bone, n = 0, zero weights, null weights, cancelling weights, NaN.
    const dualquat<T> a = random_motion<T>(g);
    const T w1 = 2, w0[2] = {0, 0}, wc[2] = {1, -1};
    CHECK(error_ulps(blend(&a, &w1, 1).real, ref(a.real)) <= 2);
    CHECK(blend(&a, &w1, 0) == dualquat<T>{});
    const dualquat<T> two[2] = {a, a};
    CHECK(blend(two, w0, 2) == dualquat<T>{});
    CHECK(blend(two, wc, 2) == dualquat<T>{});
    CHECK(error_ulps(blend(two, nullptr, 2).real, ref(a.real)) <= 2);
    const dualquat<T> bad[2] = {a, dualquat<T>{quat<T>{nan_v<T>, 0, 0, 1}, quat<T>(0, 0, 0, 0)}};
    // Fast math too: blend tests its input for NaN itself there (clang folded a visible NaN away).
    CHECK(all_nan(blend(bad, nullptr, 2).real));
}

TEMPLATE_TEST_CASE("dualquat: blending two twists about one axis keeps the axis fixed (no candy wrapper)", "[dualquat][blend]",
                   HAMILTON_REAL_TYPES) {
    using T = TestType;
    // Bone 0 is the identity, bone 1 twists by 170° about the x axis. Halfway, DLB is the 85° twist;
    // linear blending of the matrices shrinks a point at radius 1 to |cos 85°|... radius cos(85°).
    const dualquat<T> bones[2] = {dualquat<T>{}, from_rotation_translation(from_axis_angle(vec3<T>{1, 0, 0}, T(170) * detail::pi<T> / 180), vec3<T>{})};
    const T w[2] = {T(0.5), T(0.5)};
    const vec3<T> p{T(0.5), 1, 0};
    const vec3<T> q = transform_point(blend(bones, w, 2), p);
    CHECK(std::fabs(q.x - T(0.5)) <= 4 * eps<T>);
    CHECK(std::fabs(std::hypot(q.y, q.z) - 1) <= 4 * eps<T>);
    CHECK(std::fabs(std::atan2(q.z, q.y) - T(85) * detail::pi<T> / 180) <= 8 * eps<T>);
    const mat3<T> lbs = to_mat3(bones[0].real) * T(0.5) + to_mat3(bones[1].real) * T(0.5);
    const vec3<T> ql = lbs * p;
    CHECK(std::fabs(std::hypot(ql.y, ql.z) - std::cos(T(85) * detail::pi<T> / 180)) <= 8 * eps<T>);
}

TEMPLATE_TEST_CASE("dualquat: skin_points equals skin_point bit for bit, in place too", "[dualquat][batch]",
                   HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(7011);
    std::vector<dualquat<T>> palette(12);
    for (dualquat<T>& b : palette) b = random_motion<T>(g);
    const std::size_t n = 257;
    std::vector<bone_influence<T>> inf(n);
    std::vector<vec3<T>> in(n), out(n);
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t k = 0; k < 4; ++k) {
            inf[i].bone[k] = static_cast<std::uint32_t>(g() % palette.size());
            inf[i].weight[k] = k < i % 5 ? uniform<T>(g, T(0), T(1)) : T(0);
        }
        in[i] = random_vec3<T>(g, T(5));
    }
    skin_points(palette.data(), palette.size(), inf.data(), in.data(), out.data(), n);
    bool same = true, matches_blend = true;
    // Bit for bit, except where the compiler may contract a * b + c (FMA targets, fast math): it fuses
    // the same formula differently in the batch loop and in the single call, so within 4 ulps there.
    const bool contracts = HAMILTON_TEST_FMA || HAMILTON_TEST_FAST_MATH;
    auto agree = [&](const vec3<T>& got, const vec3<T>& want, const vec3<T>& p) {
        if (!contracts) return got == want;
        return error_ulps_of(quat<T>(got, T(0)), quat<L>(ref(want), 0), length(ref(p)) + length(ref(want))) <= 4;
    };
    for (std::size_t i = 0; i < n; ++i) {
        same = same && agree(out[i], skin_point(palette.data(), palette.size(), inf[i], in[i]), in[i]);
        const dualquat<T> four[4] = {palette[inf[i].bone[0]], palette[inf[i].bone[1]], palette[inf[i].bone[2]],
                                     palette[inf[i].bone[3]]};
        const vec3<T> via_blend = transform_point(blend(four, inf[i].weight, 4), in[i]);
        matches_blend = matches_blend && agree(out[i], via_blend, in[i]);
    }
    CHECK(same);
    CHECK(matches_blend);
    std::vector<vec3<T>> inplace = in;
    skin_points(palette.data(), palette.size(), inf.data(), inplace.data(), inplace.data(), n);
    CHECK(inplace == out);
    // A vertex with no weight stays where it is (identity blend).
    CHECK(out[0] == in[0]);
}

// ---------------------------------------------------------------------------------------------
// GLM

TEMPLATE_TEST_CASE("GLM parity: product, transform, construction, inverse, mat3x4_cast and dualquat_cast of unit motions",
                   "[dualquat][glm][parity]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(7012);
    worst_error w_mul, w_point, w_ctor, w_inv, w_mat, w_cast;
    for (int i = 0; i < n_random; ++i) {
        const quat<T> q = random_unit<T>(g);
        const vec3<T> t = random_vec3<T>(g, T(10)), p = random_vec3<T>(g, T(10));
        const dualquat<T> a = from_rotation_translation(q, t), b = random_motion<T>(g);
        const auto ga = to_glm_dq(a), gb = to_glm_dq(b);
        const dualquat<T> gab = from_glm_dq(ga * gb), ab = a * b;
        w_mul.add(std::max(error_ulps(ab.real, ref(gab.real)), error_ulps_of(ab.dual, ref(gab.dual), length(ref(ab.dual)) + 1)), q);
        w_point.add(point_ulps(transform_point(a, p), vec3<L>(from_glm(ga * to_glm(p))), mag(p) + mag(t)), q);
        // GLM's tdualquat(orientation, translation) is rotate-then-translate too.
        const dualquat<T> gc = from_glm_dq(glm::tdualquat<T, glm::defaultp>(to_glm(q), to_glm(t)));
        w_ctor.add(std::max(error_ulps(a.real, ref(gc.real)), error_ulps_of(a.dual, ref(gc.dual), mag(t))), q);
        const dualquat<T> gi = from_glm_dq(glm::inverse(ga)), ai = inverse(a);
        w_inv.add(std::max(error_ulps(ai.real, ref(gi.real)), error_ulps_of(ai.dual, ref(gi.dual), mag(t))), q);
        // mat3x4_cast: each glm column holds a ROW of the rigid transform (a transposed 3×4 layout).
        const glm::mat<3, 4, T, glm::defaultp> g34 = glm::mat3x4_cast(ga);
        const mat4<T> m = to_mat4(a);
        double e = 0;
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 4; ++c)
                e = std::max(e, static_cast<double>(std::fabs((L)g34[r][c] - (L)m(std::size_t(r), std::size_t(c))) / (((L)mag(t) + 1) * eps<T>)));
        w_mat.add(e, q);
        const dualquat<T> gd = from_glm_dq(glm::dualquat_cast(g34));
        const dualquat<T> ours = from_mat4(m);
        const dualquat<T> gds = dot(gd.real, ours.real) < 0 ? -gd : gd;
        w_cast.add(std::max(error_ulps(ours.real, ref(gds.real)), error_ulps_of(ours.dual, ref(gds.dual), mag(t))), q);
    }
    HAMILTON_CHECK_WORSTS(dq_ulps::compose, w_mul, w_point);
    HAMILTON_CHECK_WORSTS(4, w_ctor, w_inv);
    HAMILTON_CHECK_WORSTS(dq_ulps::matrix, w_mat, w_cast);
    // mat2x4_cast / dualquat_cast(mat2x4) store real, dual as x, y, z, w columns, and round-trip.
    const dualquat<T> a{quat<T>{1, 2, 3, 4}, quat<T>{5, 6, 7, 8}};
    const glm::mat<2, 4, T, glm::defaultp> g24 = glm::mat2x4_cast(to_glm_dq(a));
    CHECK(g24[0][0] == 1);
    CHECK(g24[0][3] == 4);
    CHECK(g24[1][3] == 8);
    CHECK(from_glm_dq(glm::dualquat_cast(g24)) == a);
}

TEMPLATE_TEST_CASE("GLM is wrong: normalize leaves real . dual != 0, so the result is not a rigid motion",
                   "[dualquat][glm][glm-wrong]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    // A motion scaled by 2 with a dual part along the real part (drift after blending or integration).
    const dualquat<T> m = from_rotation_translation(from_axis_angle(vec3<T>{1, 2, 3}, T(1)), vec3<T>{1, -2, 4});
    const dualquat<T> bad{m.real * T(2), m.dual * T(2) + m.real * T(0.5)};
    const dualquat<T> gn = from_glm_dq(glm::normalize(to_glm_dq(bad)));
    CHECK(std::fabs(dot(gn.real, gn.dual) - T(0.25)) <= 4 * eps<T>);  // GLM: real · dual = 0.25, not 0
    CHECK_FALSE(is_unit(gn));
    // GLM's point transform of that dq happens to be right (the part of dual along real drops out of
    // 2 vec(dual real̄)), but the hidden part does not drop out of a blend: blended with another
    // bone, GLM's dq moves a point elsewhere than the motion it stands for.
    const vec3<T> p{1, 1, 1};
    CHECK(length(from_glm(to_glm_dq(gn) * to_glm(p)) - transform_point(m, p)) <= 16 * eps<T> * 8);
    const dualquat<T> other = from_rotation_translation(from_axis_angle(vec3<T>{0, 1, 0}, T(2)), vec3<T>{3, 0, 1});
    const dualquat<T> truth[2] = {m, other};
    const T w[2] = {T(0.5), T(0.5)};
    const vec3<T> want = transform_point(blend(truth, w, 2), p);
    const auto glm_blend = glm::normalize(glm::lerp(to_glm_dq(gn), to_glm_dq(other), T(0.5)));
    CHECK(length(from_glm(glm_blend * to_glm(p)) - want) > T(0.05));
    const dualquat<T> ours[2] = {normalize(bad), other};
    CHECK(is_unit(ours[0]));
    CHECK(point_ulps(transform_point(blend(ours, w, 2), p), vec3<L>(want), 8) <= dq_ulps::point);
}

TEMPLATE_TEST_CASE("GLM is wrong: tdualquat(q, t) from a non-unit q is not the motion (q, t)", "[dualquat][glm][glm-wrong]",
                   HAMILTON_REAL_TYPES) {
    using T = TestType;
    const quat<T> q = from_axis_angle(vec3<T>{0, 0, 1}, detail::pi<T> / 2) * T(2);  // |q| = 2
    const vec3<T> t{1, 2, 3}, p{1, 0, 0};
    const auto gq = glm::tdualquat<T, glm::defaultp>(to_glm(q), to_glm(t));
    const vec3<T> glm_moved = from_glm(gq * to_glm(p));
    // GLM keeps |real| = 2 and its transform assumes |real| = 1: x -> (1, 12, 12), where the rigid
    // answer is (1, 3, 3).
    CHECK(point_ulps(glm_moved, vec3<L>{1, 12, 12}, 12) <= 8);
    CHECK(point_ulps(transform_point(from_rotation_translation(q, t), p), vec3<L>{1, 3, 3}, 4) <= 8);
    // GLM's inverse assumes |real| = 1 as well: inverse(dq) * dq is not the identity.
    const auto gi = glm::inverse(gq) * gq;
    CHECK(std::fabs(gi.real.w - T(1)) > T(1));
    const dualquat<T> ours = inverse(from_glm_dq(gq)) * from_glm_dq(gq);
    CHECK(error_ulps_of(ours.real, quat<L>{}, 1) <= 8);
    CHECK(error_ulps_of(ours.dual, quat<L>(0, 0, 0, 0), 4) <= 8);
}

TEMPLATE_TEST_CASE("GLM is wrong: dualquat_cast of a scaled matrix returns a non-unit dual quaternion", "[dualquat][glm][glm-wrong]",
                   HAMILTON_REAL_TYPES) {
    using T = TestType;
    const dualquat<T> m = from_rotation_translation(from_axis_angle(vec3<T>{1, 2, 3}, T(1)), vec3<T>{1, -2, 4});
    glm::mat<3, 4, T, glm::defaultp> g34 = glm::mat3x4_cast(to_glm_dq(m));
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) g34[r][c] *= T(2);  // uniform scale 2
    const dualquat<T> gd = from_glm_dq(glm::dualquat_cast(g34));
    // GLM: |real| = 1.356 (not 1), and (1, 1, 1) goes to (1.762, -1.935, 8.220), not (1.512, -0.616, 4.906).
    CHECK(std::fabs(length(gd.real) - T(1.35612)) < T(1e-4));
    CHECK(length(from_glm(to_glm_dq(gd) * glm::vec<3, T, glm::defaultp>(1, 1, 1)) - transform_point(m, vec3<T>{1, 1, 1})) > T(1));
    mat4<T> scaled = to_mat4(m);
    for (std::size_t r = 0; r < 3; ++r)
        for (std::size_t c = 0; c < 3; ++c) scaled(r, c) *= T(2);
    CHECK_FALSE(try_from_mat4(scaled));
}

TEMPLATE_TEST_CASE("GLM: lerp is the unnormalized two-bone DLB, blend normalizes it properly", "[dualquat][glm]",
                   HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(7013);
    for (int i = 0; i < 200; ++i) {
        const dualquat<T> a = random_motion<T>(g), b = random_motion<T>(g);
        const T t = uniform<T>(g, T(0), T(1));
        const dualquat<T> gl = from_glm_dq(glm::lerp(to_glm_dq(a), to_glm_dq(b), t));
        const dualquat<T> pair[2] = {a, b};
        const T w[2] = {1 - t, t};
        const dualquat<T> ours = blend(pair, w, 2);
        const dualquat<T> ref_n = normalize(gl);
        CHECK(error_ulps(ours.real, ref(ref_n.real)) <= 8);
        CHECK(error_ulps_of(ours.dual, ref(ref_n.dual), length(ref(ours.dual)) + 1) <= 32);
    }
}

TEST_CASE("dualquat: constexpr algebra", "[dualquat][constexpr]") {
    constexpr dualquatd a = from_translation(vec3d{2, 4, 6});
    constexpr dualquatd b{quatd{0, 0, 1, 0}, quatd{0, 0, 0, 0}};
    STATIC_REQUIRE((a * b).real == quatd{0, 0, 1, 0});
    STATIC_REQUIRE(translation(a) == vec3d{2, 4, 6});
    STATIC_REQUIRE(transform_point(a, vec3d{1, 1, 1}) == vec3d{3, 5, 7});
    STATIC_REQUIRE(quaternion_conjugate(a).dual == quatd{-1, -2, -3, 0});
    STATIC_REQUIRE(dual_conjugate(a).dual == quatd{-1, -2, -3, 0});
    STATIC_REQUIRE(combined_conjugate(a).dual == quatd{1, 2, 3, 0});
    STATIC_REQUIRE(inverse(a).dual == quatd{-1, -2, -3, 0});
    STATIC_REQUIRE(dualquatf(a).dual == quatf{1, 2, 3, 0});
}
