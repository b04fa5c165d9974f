// SPDX-License-Identifier: MIT
// The batch API equals the single-point path: every size around the block and vector widths, odd
// offsets (no vector alignment), in place, and each aliasing the structure-of-arrays form allows.
//
// Two kinds of equality:
//  - the same formula gives the same bits: the one-rotation forms against to_mat3(q) * v (and + t,
//    and the rotate_about formula written out), the many-pairs form against rotate(q[i], v[i]),
//    in place against out of place, SoA against AoS. The exception is a target where the compiler
//    may contract a * b + c into one fused multiply-add (g++'s default -ffp-contract=fast once -mfma
//    or -march=native is on): it may fuse a different product in the vector loop than in the scalar
//    code, which changes at most three roundings of a component, each at most half an ulp of |M| |v|
//    (plus |t|), so there "same" means within contraction_ulps;
//  - within ulps where the formula differs: the one-rotation forms against the quaternion form
//    rotate(q, v). Each side is a few roundings of a short formula (to_mat3 spends about 3 per
//    element, M v 2 more; the quaternion form about 5), so each is within ulps::arithmetic of the
//    long double rotation and the two within twice that of each other, in ulps of |v|.
#include "support/support.hpp"

#include <hamilton/batch.hpp>

#include <cstring>
#include <vector>

using namespace hamilton;
using namespace hamilton::test;

namespace {

#if defined(__FMA__) || defined(__FP_FAST_FMA) || defined(__FP_FAST_FMAF) || defined(__ARM_FEATURE_FMA)
constexpr bool may_contract = true;
#else
constexpr bool may_contract = false;
#endif
constexpr double contraction_ulps = 2;
// Fast-math builds (HAMILTON_TEST_FAST_MATH) reassociate the three-term sums of M v (+ t) and pick
// their own operation order in the vector loop and in the inlined scalar formula, so the same
// formula gives results within reassociation_ulps of |M| |v| (+ |t|), not the same bits.
constexpr bool fast_math = HAMILTON_TEST_FAST_MATH != 0;
constexpr double reassociation_ulps = 2;

const std::size_t sizes[] = {0, 1, 2, 3, 7, 8, 9, 15, 16, 17, 31, 33, 1000};

template <class T>
std::vector<vec3<T>> random_points(rng& g, std::size_t n, T scale) {
    std::vector<vec3<T>> v(n);
    for (auto& p : v) p = random_vec3<T>(g, scale);
    return v;
}

// The long double rotation of v by the unit quaternion q (the document's p -> q p q^-1).
template <class T>
vec3<long double> ref_rotate(const quat<T>& q, const vec3<T>& v) {
    const quat<long double> lq = ref(q) / length(ref(q));
    return vector_part(lq * quat<long double>::pure(ref(v)) * conjugate(lq));
}

// max |got_i - want_i| in units of eps * mag: the error in ulps of a chosen magnitude (|v| for a
// rotation, whose result has the same length).
template <class T>
double ulps_of(const vec3<T>& got, const vec3<long double>& want, long double mag) {
    const long double d = std::max({std::fabs((long double)got.x - want.x), std::fabs((long double)got.y - want.y),
                                    std::fabs((long double)got.z - want.z)});
    return static_cast<double>(d / (std::max(mag, (long double)std::numeric_limits<T>::min()) * (long double)eps<T>));
}

// got and want are the same formula's result: the same bits, or within contraction_ulps of mag
// where the compiler may fuse multiply-adds differently in different loops, or within
// reassociation_ulps under fast math.
template <class T>
bool same(const vec3<T>& got, const vec3<T>& want, long double mag) {
    if (!may_contract && !fast_math) return same_bits(got, want);
    const double tolerance = std::max(may_contract ? contraction_ulps : 0.0, fast_math ? reassociation_ulps : 0.0);
    return same_bits(got, want) || ulps_of(got, ref(want), mag) <= tolerance;
}

// Elements [1, n] of two structure-of-arrays results are the same (element 0 is front slack);
// pts[i] is the input point of element i + 1, for the magnitude.
template <class T>
bool same_soa(const std::vector<T>& ax, const std::vector<T>& ay, const std::vector<T>& az,
              const std::vector<T>& bx, const std::vector<T>& by, const std::vector<T>& bz,
              const std::vector<vec3<T>>& pts) {
    bool ok = true;
    for (std::size_t i = 0; i < pts.size(); ++i)
        ok = ok && same(vec3<T>{ax[i + 1], ay[i + 1], az[i + 1]}, vec3<T>{bx[i + 1], by[i + 1], bz[i + 1]},
                        length(ref(pts[i])));
    return ok;
}

}  // namespace

TEMPLATE_TEST_CASE("batch rotate (array of structs) equals to_mat3(q) * v bitwise and rotate(q, v) within ulps",
                   "[batch]", HAMILTON_ALL_REAL_TYPES) {
    using T = TestType;
    rng g(501);
    const quat<T> q = random_unit<T>(g);
    const mat3<T> m = to_mat3(q);
    for (std::size_t n : sizes) {
        INFO("n = " << n);
        // One element of slack at the front: data() + 1 is 12 or 24 bytes off any vector alignment.
        std::vector<vec3<T>> in_buf = random_points<T>(g, n + 1, T(10)), out_buf(n + 1);
        const vec3<T>* in = in_buf.data() + 1;
        vec3<T>* out = out_buf.data() + 1;
        const vec3<T> sentinel{T(7), T(7), T(7)};
        out_buf[0] = sentinel;
        rotate(q, in, out, n);
        CHECK(out_buf[0] == sentinel);  // nothing written before the array
        double worst_ref = 0, worst_single = 0;
        bool bitwise = true;
        for (std::size_t i = 0; i < n; ++i) {
            bitwise = bitwise && same(out[i], m * in[i], length(ref(in[i])));
            const long double mag = length(ref(in[i]));
            worst_ref = std::max(worst_ref, ulps_of(out[i], ref_rotate(q, in[i]), mag));
            worst_single = std::max(worst_single, ulps_of(out[i], ref(rotate(q, in[i])), mag));
        }
        CHECK(bitwise);
        CHECK(worst_ref <= ulps::arithmetic);
        CHECK(worst_single <= 2 * ulps::arithmetic);

        // In place gives the same bits as out of place.
        std::vector<vec3<T>> inplace(in, in + n);
        rotate(q, inplace.data(), inplace.data(), n);
        bool ok = true;
        for (std::size_t i = 0; i < n; ++i) ok = ok && same(inplace[i], out[i], length(ref(in[i])));
        CHECK(ok);
    }
}

TEMPLATE_TEST_CASE("batch rotate (structure of arrays) equals the array-of-structs form bitwise", "[batch]",
                   HAMILTON_ALL_REAL_TYPES) {
    using T = TestType;
    rng g(502);
    const quat<T> q = random_unit<T>(g);
    const mat3<T> m = to_mat3(q);
    for (std::size_t n : sizes) {
        INFO("n = " << n);
        const std::vector<vec3<T>> pts = random_points<T>(g, n, T(3));
        // Arrays of n + 1 used from index 1: one element off any vector alignment.
        std::vector<T> x(n + 1), y(n + 1), z(n + 1), ox(n + 1, T(7)), oy(n + 1, T(7)), oz(n + 1, T(7));
        for (std::size_t i = 0; i < n; ++i) {
            x[i + 1] = pts[i].x;
            y[i + 1] = pts[i].y;
            z[i + 1] = pts[i].z;
        }
        rotate(q, x.data() + 1, y.data() + 1, z.data() + 1, ox.data() + 1, oy.data() + 1, oz.data() + 1, n);
        CHECK(ox[0] == T(7));
        CHECK(oy[0] == T(7));
        CHECK(oz[0] == T(7));
        bool bitwise = true;
        for (std::size_t i = 0; i < n; ++i)
            bitwise = bitwise && same(vec3<T>{ox[i + 1], oy[i + 1], oz[i + 1]}, m * pts[i], length(ref(pts[i])));
        CHECK(bitwise);

        // In place.
        std::vector<T> ix(x), iy(y), iz(z);
        rotate(q, ix.data() + 1, iy.data() + 1, iz.data() + 1, ix.data() + 1, iy.data() + 1, iz.data() + 1, n);
        CHECK(same_soa(ix, iy, iz, ox, oy, oz, pts));

        // Outputs that are the inputs permuted (out x = in y, ...): each element is read before written.
        std::vector<T> a(x), b(y), c(z);
        rotate(q, a.data() + 1, b.data() + 1, c.data() + 1, b.data() + 1, c.data() + 1, a.data() + 1, n);
        CHECK(same_soa(b, c, a, ox, oy, oz, pts));
    }
}

TEMPLATE_TEST_CASE("batch transform and rotate_about equal their single-point formulas", "[batch]",
                   HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(503);
    const quat<T> q = random_unit<T>(g);
    const mat3<T> m = to_mat3(q);
    const vec3<T> t = random_vec3<T>(g, T(5));
    for (std::size_t n : sizes) {
        INFO("n = " << n);
        std::vector<vec3<T>> in_buf = random_points<T>(g, n + 1, T(10));
        const vec3<T>* in = in_buf.data() + 1;
        std::vector<vec3<T>> out(n), about(n);
        transform(q, t, in, out.data(), n);
        rotate_about(q, t, in, about.data(), n);
        std::vector<T> x(n), y(n), z(n), ox(n), oy(n), oz(n), ax(n), ay(n), az(n);
        for (std::size_t i = 0; i < n; ++i) {
            x[i] = in[i].x;
            y[i] = in[i].y;
            z[i] = in[i].z;
        }
        transform(q, t, x.data(), y.data(), z.data(), ox.data(), oy.data(), oz.data(), n);
        rotate_about(q, t, x.data(), y.data(), z.data(), ax.data(), ay.data(), az.data(), n);
        bool bits_transform = true, bits_about = true, bits_soa = true;
        double worst_single = 0;
        for (std::size_t i = 0; i < n; ++i) {
            const long double mag = std::max(length(ref(in[i])), length(ref(t)));
            const long double mag_about = length(ref(in[i] - t)) + length(ref(t));
            bits_transform = bits_transform && same(out[i], m * in[i] + t, mag);
            bits_transform = bits_transform && same(out[i], transform_point(to_mat4(q, t), in[i]), mag);
            bits_about = bits_about && same(about[i], m * (in[i] - t) + t, mag_about);
            bits_soa = bits_soa && same(vec3<T>{ox[i], oy[i], oz[i]}, out[i], mag) &&
                       same(vec3<T>{ax[i], ay[i], az[i]}, about[i], mag_about);
            // Against the single-point rotate_about (quaternion form): ulps of the magnitudes involved.
            const vec3<T> want = rotate_about(q, t, in[i]);
            worst_single = std::max(worst_single, ulps_of(about[i], ref(want),
                                                          std::max(length(ref(in[i] - t)), length(ref(t)))));
        }
        CHECK(bits_transform);
        CHECK(bits_about);
        CHECK(bits_soa);
        CHECK(worst_single <= 2 * ulps::arithmetic);

        // In place.
        std::vector<vec3<T>> p(in, in + n), r(in, in + n);
        transform(q, t, p.data(), p.data(), n);
        rotate_about(q, t, r.data(), r.data(), n);
        bool ok = true;
        for (std::size_t i = 0; i < n; ++i)
            ok = ok && same(p[i], out[i], std::max(length(ref(in[i])), length(ref(t)))) &&
                 same(r[i], about[i], length(ref(in[i] - t)) + length(ref(t)));
        CHECK(ok);
    }
}

TEMPLATE_TEST_CASE("batch rotate of many pairs equals rotate(q[i], v[i]) bitwise", "[batch]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(504);
    for (std::size_t n : sizes) {
        INFO("n = " << n);
        const std::vector<quat<T>> qs = random_units<T>(g, n + 1);
        std::vector<vec3<T>> in_buf = random_points<T>(g, n + 1, T(10)), out_buf(n + 1);
        const quat<T>* q = qs.data() + 1;  // 16 or 32 bytes in: off 64-byte alignment
        const vec3<T>* in = in_buf.data() + 1;
        vec3<T>* out = out_buf.data() + 1;
        rotate(q, in, out, n);
        bool bitwise = true, exact_bits = true;
        double worst_ref = 0, worst_single = 0;
        for (std::size_t i = 0; i < n; ++i) {
            bitwise = bitwise && same(out[i], rotate(q[i], in[i]), length(ref(in[i])));
            exact_bits = exact_bits && same_bits(out[i], rotate(q[i], in[i]));
            worst_ref = std::max(worst_ref, ulps_of(out[i], ref_rotate(q[i], in[i]), length(ref(in[i]))));
            worst_single = std::max(worst_single, ulps_of(out[i], ref(rotate(q[i], in[i])), length(ref(in[i]))));
        }
        if (HAMILTON_TEST_ROTATE_EXACT && !fast_math) {
            // The kernels run rotate()'s formula (rotate_terms), fused in the same fixed order on FMA
            // targets: the same bits, not merely within contraction_ulps.
            CHECK(exact_bits);
        } else if (HAMILTON_TEST_ROTATE_EXACT) {
            CHECK(bitwise);  // fast math: within reassociation_ulps
        } else {
            // FMA left to the compiler: both within ulps::arithmetic of the rotation (worst_ref).
            CHECK(worst_single <= 2 * ulps::arithmetic);
        }
        if (fast_math) {
            // Fast math (recip: g++ normalizes float with rsqrt + one Newton step): random_unit's
            // q[i] is an ulp or two off unit, and rotate's formula for a non-unit q is
            // v + |q|² (R v - v), off the rotation by at most 2 |(|q|² - 1)| |v|: that much more.
            long double unit_slack = 0;
            for (std::size_t i = 0; i < n; ++i)
                unit_slack = std::max(unit_slack, std::fabs(length_squared(ref(q[i])) - 1) / (long double)eps<T>);
            CHECK(worst_ref <= ulps::arithmetic + 2 * static_cast<double>(unit_slack));
        } else {
            CHECK(worst_ref <= ulps::arithmetic);
        }

        std::vector<vec3<T>> p(in, in + n);
        rotate(q, p.data(), p.data(), n);
        bool ok = true, ok_bits = true;
        for (std::size_t i = 0; i < n; ++i) {
            ok = ok && same(p[i], out[i], length(ref(in[i])));
            ok_bits = ok_bits && same_bits(p[i], out[i]);
        }
        CHECK(ok);
        if (HAMILTON_TEST_ROTATE_EXACT && !fast_math) CHECK(ok_bits);
    }
}

TEMPLATE_TEST_CASE("batch rotate: NaN in a point stays in that point (non-unit q: test_preconditions.cpp)",
                   "[batch]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(505);
    const quat<T> u = random_unit<T>(g);
    std::vector<vec3<T>> in = random_points<T>(g, 20, T(1)), out(20);
    // NaN in a point stays in that point only.
    in[5].y = std::numeric_limits<T>::quiet_NaN();
    rotate(u, in.data(), out.data(), in.size());
    CHECK(hamilton::test::is_nan(out[5].x));
    CHECK_FALSE(hamilton::test::is_nan(out[4].x));
    CHECK_FALSE(hamilton::test::is_nan(out[6].z));
}

TEMPLATE_TEST_CASE("batch rotate over more than 8 MiB of output (streaming stores where the target has them)",
                   "[batch]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(506);
    const quat<T> q = random_unit<T>(g);
    const mat3<T> m = to_mat3(q);
    const vec3<T> c = random_vec3<T>(g, T(2));
    const std::size_t n = (std::size_t(8) << 20) / sizeof(vec3<T>) + 21;  // above the threshold, odd tail
    const vec3<T> sentinel{T(7), T(7), T(7)};
    const std::size_t offsets[] = {0, 1, 5};  // output start 0, 12 (24) and 60 (120) bytes into the buffer
    for (std::size_t offset : offsets) {
        INFO("offset " << offset);
        std::vector<vec3<T>> in = random_points<T>(g, n, T(4)), out_buf(n + 6, sentinel);
        vec3<T>* out = out_buf.data() + offset;
        rotate(q, in.data(), out, n);
        bool ok = true;
        for (std::size_t i = 0; i < n; ++i) ok = ok && same(out[i], m * in[i], length(ref(in[i])));
        CHECK(ok);
        CHECK(out_buf[offset + n] == sentinel);
        if (offset > 0) CHECK(out_buf[offset - 1] == sentinel);
        rotate_about(q, c, in.data(), out, n);
        ok = true;
        for (std::size_t i = 0; i < n; ++i)
            ok = ok && same(out[i], m * (in[i] - c) + c, length(ref(in[i] - c)) + length(ref(c)));
        CHECK(ok);

        std::vector<T> x(n), y(n), z(n), ox(n + 6, T(7)), oy(n + 6, T(7)), oz(n + 6, T(7));
        for (std::size_t i = 0; i < n; ++i) {
            x[i] = in[i].x;
            y[i] = in[i].y;
            z[i] = in[i].z;
        }
        rotate(q, x.data(), y.data(), z.data(), ox.data() + offset, oy.data() + offset, oz.data() + offset, n);
        ok = true;
        for (std::size_t i = 0; i < n; ++i)
            ok = ok && same(vec3<T>{ox[offset + i], oy[offset + i], oz[offset + i]}, m * in[i], length(ref(in[i])));
        CHECK(ok);
        CHECK(ox[offset + n] == T(7));
        CHECK(oz[offset + n] == T(7));
    }
}
