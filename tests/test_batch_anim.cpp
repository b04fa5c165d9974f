// SPDX-License-Identifier: MIT
// The animation and skinning batch functions equal their single-element functions bit for bit:
// normalize, compose (a * b), nlerp and slerp (one weight and a weight per element), the skinning
// palettes (to_mat4, to_rows3x4, with and without scale) and the pairs rotation in the
// structure-of-arrays layout. Every size around the block width, one element off any vector
// alignment, in place, both layouts, and inputs that take the cold paths (zero, NaN, infinite, huge,
// tiny) in some blocks. Where the target may contract a * b + c into an FMA (g++'s default with
// -mfma or -march=native) the compiler may fuse differently in the vector loop than in the scalar
// code, so there "same" means within contraction_ulps of the result's magnitude, as in test_batch.cpp.
#include "support/support.hpp"

#include <hamilton/batch.hpp>
#include <hamilton/interpolation.hpp>

#include <cstring>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

using namespace hamilton;
using namespace hamilton::test;

namespace {

constexpr long double contraction_ulps = 4;
// Fast-math builds (HAMILTON_TEST_FAST_MATH) reassociate sums and turn divisions and square roots
// into reciprocals (rsqrt + one Newton step for g++ float) with each inlining context choosing its
// own order, so the vector loop and the scalar function agree within reassociation_ulps of the
// result's magnitude, not bit for bit.
constexpr bool fast_math = HAMILTON_TEST_FAST_MATH != 0;
constexpr long double reassociation_ulps = 4;

const std::size_t sizes[] = {0, 1, 2, 15, 16, 17, 31, 33, 64, 1000};

template <class T>
bool same_value(T a, T b, long double mag) {
    // NaN read from the bits: -ffinite-math-only folds std::isnan to false.
    if (hamilton::test::is_nan(a) || hamilton::test::is_nan(b)) return hamilton::test::is_nan(a) && hamilton::test::is_nan(b);
    const bool bits = hamilton::test::same_bits(a, b);
    if (bits || (!target_may_contract && !fast_math)) return bits;
    const long double tolerance = std::max(target_may_contract ? contraction_ulps : 0.0L,
                                           fast_math ? reassociation_ulps : 0.0L);
    return std::fabs((long double)a - (long double)b) <= tolerance * mag * (long double)eps<T>;
}
template <class T>
bool same(const quat<T>& a, const quat<T>& b) {
    const long double mag = std::max((long double)length(b), 1.0L);
    return same_value(a.x, b.x, mag) && same_value(a.y, b.y, mag) && same_value(a.z, b.z, mag) &&
           same_value(a.w, b.w, mag);
}

// (rx[i], ry[i], rz[i]) == rotate(q[i], (x[i], y[i], z[i])) for i in [from, to), by same_value.
template <class T>
bool pairs_rotated(const std::vector<quat<T>>& q, const std::vector<T>& x, const std::vector<T>& y,
                   const std::vector<T>& z, const std::vector<T>& rx, const std::vector<T>& ry,
                   const std::vector<T>& rz, std::size_t from, std::size_t to) {
    bool ok = true;
    for (std::size_t i = from; i < to; ++i) {
        const vec3<T> want = rotate(q[i], vec3<T>{x[i], y[i], z[i]});
        const long double mag = length(ref(vec3<T>{x[i], y[i], z[i]}));
        ok = ok && same_value(rx[i], want.x, mag) && same_value(ry[i], want.y, mag) && same_value(rz[i], want.z, mag);
    }
    return ok;
}

// Mostly unit quaternions, some far from unit, and one hostile value in some blocks (so those
// blocks take the cold path while the others stay on the fast one).
template <class T>
std::vector<quat<T>> inputs(rng& g, std::size_t n) {
    const T inf = std::numeric_limits<T>::infinity(), nan = std::numeric_limits<T>::quiet_NaN();
    const T huge = std::numeric_limits<T>::max() / T(4), tiny = std::numeric_limits<T>::denorm_min();
    const quat<T> hostile[] = {{0, 0, 0, 0}, {nan, 0, 0, 1}, {inf, 0, 0, 1}, {huge, huge, 0, 0},
                               {tiny, 0, 0, 0}, {0, 0, -inf, -inf}};
    std::vector<quat<T>> v(n);
    for (std::size_t i = 0; i < n; ++i) {
        const unsigned kind = static_cast<unsigned>(g() % 40);
        if (kind == 0 && i % 48 < 16) v[i] = hostile[g() % 6];  // blocks 0, 3, 6, ... only
        else if (kind < 8) v[i] = random_general<T>(g, 3);
        else v[i] = random_unit<T>(g);
    }
    return v;
}

template <class T>
struct soa {
    std::vector<T> x, y, z, w;
    explicit soa(const std::vector<quat<T>>& q) {
        for (const auto& e : q) {
            x.push_back(e.x);
            y.push_back(e.y);
            z.push_back(e.z);
            w.push_back(e.w);
        }
    }
    quat_arrays<T> view() { return {x.data(), y.data(), z.data(), w.data()}; }
    quat<T> operator[](std::size_t i) const { return {x[i], y[i], z[i], w[i]}; }
};

// Runs `batch` on element 1.. of buffers of n + 1 (one element off alignment), checks element 0
// untouched and every element i against `want(i)`; then in place (out == first input) and in the
// structure-of-arrays layout through `batch_soa`.
template <class T, class Batch, class BatchSoa, class Want>
void check_unary_like(const std::vector<quat<T>>& a_buf, std::size_t n, Batch batch, BatchSoa batch_soa, Want want) {
    const quat<T> sentinel{7, 7, 7, 7};
    std::vector<quat<T>> out_buf(n + 1, sentinel);
    batch(a_buf.data() + 1, out_buf.data() + 1);
    CHECK(out_buf[0] == sentinel);
    bool ok = true;
    for (std::size_t i = 0; i < n; ++i) ok = ok && same(out_buf[i + 1], want(i));
    CHECK(ok);

    std::vector<quat<T>> inplace(a_buf);
    batch(inplace.data() + 1, inplace.data() + 1);
    ok = true;
    for (std::size_t i = 0; i < n; ++i) ok = ok && same(inplace[i + 1], want(i));
    CHECK(ok);

    soa<T> in(a_buf), out(std::vector<quat<T>>(n + 1, sentinel));
    auto shift = [](quat_arrays<T> v) { return quat_arrays<T>{v.x + 1, v.y + 1, v.z + 1, v.w + 1}; };
    batch_soa(shift(in.view()), shift(out.view()));
    CHECK(out[0] == sentinel);
    ok = true;
    for (std::size_t i = 0; i < n; ++i) ok = ok && same(out[i + 1], want(i));
    CHECK(ok);
    batch_soa(shift(in.view()), shift(in.view()));  // in place
    ok = true;
    for (std::size_t i = 0; i < n; ++i) ok = ok && same(in[i + 1], want(i));
    CHECK(ok);
}

template <class W>
std::string weight_text(W w) {
    if constexpr (std::is_pointer_v<W>) return (void)w, "a weight per element";
    else return "t = " + std::to_string(w);
}

// Batch nlerp and slerp with the weight w (one T, or a const T* with a weight per element) against
// nlerp(a[i], b[i], w) and slerp(a[i], b[i], w), in every layout check_unary_like covers.
template <class T, class W>
void check_blends(const std::vector<quat<T>>& a, const std::vector<quat<T>>& b, W w, std::size_t n) {
    soa<T> bs(b);
    const quat_arrays<const T> bv{bs.x.data() + 1, bs.y.data() + 1, bs.z.data() + 1, bs.w.data() + 1};
    const auto weight = [&](std::size_t i) -> T {
        if constexpr (std::is_pointer_v<W>) return w[i];
        else return (void)i, w;
    };
    INFO(weight_text(w));
    INFO("nlerp");
    check_unary_like<T>(
        a, n, [&](const quat<T>* in, quat<T>* out) { nlerp(in, b.data() + 1, w, out, n); },
        [&](quat_arrays<T> in, quat_arrays<T> out) { nlerp(in, bv, w, out, n); },
        [&](std::size_t i) { return nlerp(a[i + 1], b[i + 1], weight(i)); });
    INFO("slerp");
    check_unary_like<T>(
        a, n, [&](const quat<T>* in, quat<T>* out) { slerp(in, b.data() + 1, w, out, n); },
        [&](quat_arrays<T> in, quat_arrays<T> out) { slerp(in, bv, w, out, n); },
        [&](std::size_t i) { return slerp(a[i + 1], b[i + 1], weight(i)); });
}

}  // namespace

TEMPLATE_TEST_CASE("batch normalize equals normalize(q[i]) bitwise, degenerate elements included", "[batch]",
                   HAMILTON_ALL_REAL_TYPES) {
    using T = TestType;
    rng g(601);
    for (std::size_t n : sizes) {
        INFO("n = " << n);
        const std::vector<quat<T>> a = inputs<T>(g, n + 1);
        check_unary_like<T>(
            a, n, [n](const quat<T>* in, quat<T>* out) { normalize(in, out, n); },
            [n](quat_arrays<T> in, quat_arrays<T> out) { normalize(in, out, n); },
            [&](std::size_t i) { return normalize(a[i + 1]); });
    }
}

TEMPLATE_TEST_CASE("batch compose equals a[i] * b[i] bitwise", "[batch]", HAMILTON_ALL_REAL_TYPES) {
    using T = TestType;
    rng g(602);
    for (std::size_t n : sizes) {
        INFO("n = " << n);
        const std::vector<quat<T>> a = inputs<T>(g, n + 1), b = inputs<T>(g, n + 1);
        soa<T> bs(b);
        const quat_arrays<const T> bv{bs.x.data() + 1, bs.y.data() + 1, bs.z.data() + 1, bs.w.data() + 1};
        check_unary_like<T>(
            a, n, [&](const quat<T>* in, quat<T>* out) { compose(in, b.data() + 1, out, n); },
            [&](quat_arrays<T> in, quat_arrays<T> out) { compose(in, bv, out, n); },
            [&](std::size_t i) { return a[i + 1] * b[i + 1]; });
        // The second factor in place.
        std::vector<quat<T>> c(b);
        compose(a.data() + 1, c.data() + 1, c.data() + 1, n);
        bool ok = true;
        for (std::size_t i = 0; i < n; ++i) ok = ok && same(c[i + 1], a[i + 1] * b[i + 1]);
        CHECK(ok);
        // The second factor in place, structure of arrays (its kernel reads the eight arrays directly).
        soa<T> as(a), cs(b);
        const quat_arrays<T> cv{cs.x.data() + 1, cs.y.data() + 1, cs.z.data() + 1, cs.w.data() + 1};
        compose(quat_arrays<const T>{as.x.data() + 1, as.y.data() + 1, as.z.data() + 1, as.w.data() + 1}, cv, cv, n);
        ok = true;
        for (std::size_t i = 0; i < n; ++i) ok = ok && same(cs[i + 1], a[i + 1] * b[i + 1]);
        CHECK(ok);
    }
}

TEMPLATE_TEST_CASE("batch nlerp and slerp equal nlerp(a[i], b[i], t) and slerp(a[i], b[i], t) bitwise",
                   "[batch]", HAMILTON_ALL_REAL_TYPES) {
    using T = TestType;
    rng g(603);
    for (std::size_t n : sizes) {
        INFO("n = " << n);
        // Unit inputs as the contracts ask (asserted), and NaN (which passes the check and must come
        // out as the single-element functions give it) where inputs() put a hostile value.
        std::vector<quat<T>> a = inputs<T>(g, n + 1), b = inputs<T>(g, n + 1);
        const quat<T> nan_q{nan_v<T>, nan_v<T>, nan_v<T>, nan_v<T>};
        for (auto* v : {&a, &b})
            for (auto& q : *v) {
                const T l = length_squared(q);
                q = hamilton::test::is_finite(l) && l >= T(1e-4) && l <= T(1e4) ? normalize(q) : nan_q;
            }
        std::vector<T> ts(n + 1);
        for (auto& t : ts) t = uniform<T>(g, T(-0.25), T(1.25));
        // And now and then a weight outside [-1, 2], which float slerp takes through <cmath>.
        for (std::size_t i = 40; i < ts.size(); i += 211) ts[i] = i % 2 ? T(2.5) : T(-1.5);
        check_blends(a, b, T(0.3), n);
        check_blends<T>(a, b, ts.data() + 1, n);
    }
}

// The test above puts a NaN or an extreme weight into nearly every chunk of 64 (the kernels' unit),
// so those chunks go element by element; here every element is unit and every weight in [-1, 2],
// so every chunk takes the vector path (float slerp: the polynomial kernel; nlerp: the lanes).
TEMPLATE_TEST_CASE("batch nlerp and slerp on clean input (every chunk vectorized) equal nlerp and slerp bitwise",
                   "[batch]", HAMILTON_ALL_REAL_TYPES) {
    using T = TestType;
    rng g(613);
    for (std::size_t n : sizes) {
        INFO("n = " << n);
        std::vector<quat<T>> a(n + 1), b(n + 1);
        for (auto& q : a) q = random_unit<T>(g);
        for (auto& q : b) q = random_unit<T>(g);
        std::vector<T> ts(n + 1);
        for (auto& t : ts) t = uniform<T>(g, T(-1), T(2));
        for (const T t : {T(0.3), T(0.7), T(-0.75), T(1.9)}) check_blends(a, b, t, n);  // both ends, extrapolation
        check_blends<T>(a, b, ts.data() + 1, n);
    }
}

TEMPLATE_TEST_CASE("skinning palettes equal to_mat4(q[i], t[i]) and to_mat3 with scaled columns bitwise",
                   "[batch]", HAMILTON_ALL_REAL_TYPES) {
    using T = TestType;
    rng g(604);
    // Mixed input (nearly every chunk of 64 has a far or hostile element, so takes to_mat3 per
    // element) and clean unit input (every full chunk on the vector kernel).
    for (const bool clean : {false, true})
        for (std::size_t n : sizes) {
            INFO("n = " << n << (clean ? ", clean input" : ", mixed input"));
            const std::vector<quat<T>> q = clean ? random_units<T>(g, n) : inputs<T>(g, n);
            std::vector<vec3<T>> t(n), s3(n);
            std::vector<T> s1(n);
            for (std::size_t i = 0; i < n; ++i) {
                t[i] = random_vec3<T>(g, T(50));
                s3[i] = random_vec3<T>(g, T(2));
                s1[i] = uniform<T>(g, T(0.1), T(3));
            }
            // want(i) = the scaled matrix and translation, from the single-element functions.
            auto check = [&](const char* what, auto&& batch_m4, auto&& batch_rows, auto&& scale_of) {
                INFO(what);
                std::vector<mat4<T>> m4(n + 1);
                std::vector<T> rows(12 * n + 1, T(7));
                batch_m4(m4.data());
                batch_rows(rows.data());
                CHECK(rows[12 * n] == T(7));  // nothing written past the end
                bool ok = true;
                for (std::size_t i = 0; i < n; ++i) {
                    mat3<T> m = to_mat3(q[i]);
                    const vec3<T> s = scale_of(i);
                    for (std::size_t c = 0; c < 3; ++c)
                        for (std::size_t r = 0; r < 3; ++r) m(r, c) = m(r, c) * (c == 0 ? s.x : c == 1 ? s.y : s.z);
                    const mat4<T> want(m, t[i]);
                    const long double mag = std::max({(long double)s.x, (long double)s.y, (long double)s.z, 1.0L}) *
                                            std::max((long double)length(t[i]), 1.0L);
                    for (std::size_t r = 0; r < 4; ++r)
                        for (std::size_t c = 0; c < 4; ++c) {
                            ok = ok && same_value(m4[i](r, c), want(r, c), mag);
                            if (r < 3) ok = ok && same_value(rows[12 * i + 4 * r + c], want(r, c), mag);
                        }
                }
                CHECK(ok);
                CHECK(m4[n] == mat4<T>{});  // nothing written past the end
            };
            check(
                "no scale", [&](mat4<T>* out) { to_mat4(q.data(), t.data(), out, n); },
                [&](T* out) { to_rows3x4(q.data(), t.data(), out, n); }, [](std::size_t) { return vec3<T>{1, 1, 1}; });
            check(
                "uniform scale", [&](mat4<T>* out) { to_mat4(q.data(), t.data(), s1.data(), out, n); },
                [&](T* out) { to_rows3x4(q.data(), t.data(), s1.data(), out, n); },
                [&](std::size_t i) { return vec3<T>{s1[i], s1[i], s1[i]}; });
            check(
                "per-axis scale", [&](mat4<T>* out) { to_mat4(q.data(), t.data(), s3.data(), out, n); },
                [&](T* out) { to_rows3x4(q.data(), t.data(), s3.data(), out, n); }, [&](std::size_t i) { return s3[i]; });
            // Without scale the palette is exactly to_mat4(q, t).
            std::vector<mat4<T>> m4(n);
            to_mat4(q.data(), t.data(), m4.data(), n);
            bool ok = true;
            for (std::size_t i = 0; i < n; ++i) {
                const mat4<T> want = to_mat4(q[i], t[i]);
                for (std::size_t k = 0; k < 16; ++k)
                    ok = ok && same_value(m4[i].data[k], want.data[k], std::max((long double)length(t[i]), 1.0L));
            }
            CHECK(ok);
        }
}

// An output larger than detail::stream_bytes takes the non-temporal stores (x86): the same
// bits, from both an aligned and a misaligned (plain-store) start.
TEMPLATE_TEST_CASE("skinning palettes larger than the caches equal to_mat4(q[i], t[i]) bitwise", "[batch]", float,
                   double) {
    using T = TestType;
    rng g(606);
    const std::size_t n = hamilton::detail::stream_bytes / (12 * sizeof(T)) + 33;
    for (const bool clean : {false, true}) {
        INFO((clean ? "clean input (every chunk on the streaming kernel)" : "mixed input"));
        const std::vector<quat<T>> q = clean ? random_units<T>(g, n) : inputs<T>(g, n);
        std::vector<vec3<T>> t(n);
        for (std::size_t i = 0; i < n; ++i) t[i] = random_vec3<T>(g, T(50));
        std::vector<mat4<T>> m4(n + 1);
        std::vector<T> rows(12 * n + 8, T(7));
        for (std::size_t offset : {std::size_t(0), std::size_t(1)}) {
            INFO("offset " << offset);
            to_mat4(q.data(), t.data(), m4.data() + offset, n - offset);
            to_rows3x4(q.data(), t.data(), rows.data() + offset, n - offset);
            bool ok = true;
            for (std::size_t i = 0; i + offset < n; ++i) {
                const mat4<T> want = to_mat4(q[i], t[i]);
                const long double mag = std::max((long double)length(t[i]), 1.0L);
                for (std::size_t r = 0; r < 4; ++r)
                    for (std::size_t c = 0; c < 4; ++c) {
                        ok = ok && same_value(m4[i + offset](r, c), want(r, c), mag);
                        if (r < 3) ok = ok && same_value(rows[offset + 12 * i + 4 * r + c], want(r, c), mag);
                    }
            }
            CHECK(ok);
        }
        CHECK(rows[12 * n] == T(7));
    }
}

// Outputs of at least detail::stream_bytes go chunk by chunk through the stack and out by
// non-temporal stores (x86 with AVX; plain copies elsewhere): compose in both layouts, in place and
// not, and the SoA pairs rotation, from a 16-byte-aligned start and (offset 1: 4 or 8 bytes off for
// the arrays) a misaligned one, equal the single-element functions, and nothing around the output
// is written.
TEMPLATE_TEST_CASE("batch compose and SoA pairs larger than the caches equal the single-element results bitwise",
                   "[batch]", float, double) {
    using T = TestType;
    rng g(607);
    const std::size_t n = hamilton::detail::stream_bytes / sizeof(quat<T>) + 33;
    const std::vector<quat<T>> a = inputs<T>(g, n + 1), b = inputs<T>(g, n + 1);
    const quat<T> seven{7, 7, 7, 7};
    for (const std::size_t offset : {std::size_t(0), std::size_t(1)}) {
        INFO("offset " << offset);
        const std::size_t m = n - offset;
        // Where the exact product overflows T (inputs() has max / 4 components) and the target may
        // contract, a component is inf or NaN depending on which products the compiler fused in that
        // loop (fma(h, h, -h * h) = -inf where h * h - h * h = NaN): there both must be non-finite,
        // component by component (8 MiB of inputs meet such elements; the small sizes above happen to
        // agree bit for bit).
        const auto agrees = [](const quat<T>& got, const quat<T>& p, const quat<T>& q) {
            const quat<T> want = p * q;
            const long double terms = length(ref(p)) * length(ref(q));  // bounds every |term| of a component
            constexpr long double max = std::numeric_limits<T>::max();
            if (!target_may_contract || !(terms > max)) return same(got, want);
            const auto agree = [terms](T r, T w) {
                const bool r_finite = std::fabs((long double)r) <= max, w_finite = std::fabs((long double)w) <= max;
                if (!r_finite || !w_finite) return !r_finite && !w_finite;
                return same_value(r, w, terms);
            };
            return agree(got.x, want.x) && agree(got.y, want.y) && agree(got.z, want.z) && agree(got.w, want.w);
        };
        const auto check_quats = [&](const auto& at) {
            bool ok = true;
            for (std::size_t i = 0; i < m; ++i) ok = ok && agrees(at(offset + i), a[offset + i], b[offset + i]);
            return ok;
        };
        std::vector<quat<T>> out(n + 1, seven);
        compose(a.data() + offset, b.data() + offset, out.data() + offset, m);
        CHECK(check_quats([&](std::size_t i) { return out[i]; }));
        CHECK(same_bits(out[offset == 0 ? n : 0], seven));
        std::vector<quat<T>> c(a);  // the first factor in place
        compose(c.data() + offset, b.data() + offset, c.data() + offset, m);
        CHECK(check_quats([&](std::size_t i) { return c[i]; }));
        soa<T> as(a), bs(b), os(std::vector<quat<T>>(n + 1, seven));
        const auto view = [offset](soa<T>& v) {
            return quat_arrays<T>{v.x.data() + offset, v.y.data() + offset, v.z.data() + offset, v.w.data() + offset};
        };
        compose(quat_arrays<const T>(view(as)), quat_arrays<const T>(view(bs)), view(os), m);
        CHECK(check_quats([&](std::size_t i) { return quat<T>{os.x[i], os.y[i], os.z[i], os.w[i]}; }));
        const std::size_t edge = offset == 0 ? n : 0;
        CHECK(same_bits(quat<T>{os.x[edge], os.y[edge], os.z[edge], os.w[edge]}, seven));
        compose(quat_arrays<const T>(view(as)), quat_arrays<const T>(view(bs)), view(bs), m);  // in place
        CHECK(check_quats([&](std::size_t i) { return quat<T>{bs.x[i], bs.y[i], bs.z[i], bs.w[i]}; }));
    }
    // The SoA pairs rotation: 3 · sizeof(T) bytes of output an element.
    const std::size_t np = hamilton::detail::stream_bytes / (3 * sizeof(T)) + 33;
    const std::vector<quat<T>> q = random_units<T>(g, np + 1);
    soa<T> qs(q);
    std::vector<T> x(np + 1), y(np + 1), z(np + 1);
    for (std::size_t i = 0; i <= np; ++i) {
        const vec3<T> v = random_vec3<T>(g, T(10));
        x[i] = v.x, y[i] = v.y, z[i] = v.z;
    }
    for (const std::size_t offset : {std::size_t(0), std::size_t(1)}) {
        INFO("pairs, offset " << offset);
        const std::size_t m = np - offset;
        const quat_arrays<const T> qv{qs.x.data() + offset, qs.y.data() + offset, qs.z.data() + offset,
                                      qs.w.data() + offset};
        const auto check_points = [&](const std::vector<T>& rx, const std::vector<T>& ry, const std::vector<T>& rz) {
            return pairs_rotated(q, x, y, z, rx, ry, rz, offset, np);
        };
        std::vector<T> ox(np + 1, T(7)), oy(np + 1, T(7)), oz(np + 1, T(7));
        rotate(qv, x.data() + offset, y.data() + offset, z.data() + offset, ox.data() + offset, oy.data() + offset,
               oz.data() + offset, m);
        CHECK(check_points(ox, oy, oz));
        const std::size_t edge = offset == 0 ? np : 0;
        CHECK((ox[edge] == T(7) && oy[edge] == T(7) && oz[edge] == T(7)));
        std::vector<T> px(x), py(y), pz(z);  // in place
        rotate(qv, px.data() + offset, py.data() + offset, pz.data() + offset, px.data() + offset, py.data() + offset,
               pz.data() + offset, m);
        CHECK(check_points(px, py, pz));
    }
}

TEMPLATE_TEST_CASE("batch rotate of pairs in the structure-of-arrays layout equals rotate(q[i], v[i]) bitwise",
                   "[batch]", HAMILTON_ALL_REAL_TYPES) {
    using T = TestType;
    rng g(605);
    for (std::size_t n : sizes) {
        INFO("n = " << n);
        const std::vector<quat<T>> q = random_units<T>(g, n + 1);
        soa<T> qs(q);
        const quat_arrays<const T> qv{qs.x.data() + 1, qs.y.data() + 1, qs.z.data() + 1, qs.w.data() + 1};
        std::vector<T> x(n + 1), y(n + 1), z(n + 1), ox(n + 1, T(7)), oy(n + 1, T(7)), oz(n + 1, T(7));
        for (std::size_t i = 0; i <= n; ++i) {
            const vec3<T> v = random_vec3<T>(g, T(10));
            x[i] = v.x;
            y[i] = v.y;
            z[i] = v.z;
        }
        rotate(qv, x.data() + 1, y.data() + 1, z.data() + 1, ox.data() + 1, oy.data() + 1, oz.data() + 1, n);
        CHECK(ox[0] == T(7));
        CHECK(oz[0] == T(7));
        auto check = [&](const std::vector<T>& rx, const std::vector<T>& ry, const std::vector<T>& rz) {
            return pairs_rotated(q, x, y, z, rx, ry, rz, 1, n + 1);
        };
        CHECK(check(ox, oy, oz));
        // Against the array-of-structs pairs form.
        std::vector<vec3<T>> in(n), out(n);
        for (std::size_t i = 0; i < n; ++i) in[i] = {x[i + 1], y[i + 1], z[i + 1]};
        rotate(q.data() + 1, in.data(), out.data(), n);
        bool ok = true;
        for (std::size_t i = 0; i < n; ++i) {
            const long double mag = length(ref(in[i]));
            ok = ok && same_value(out[i].x, ox[i + 1], mag) && same_value(out[i].y, oy[i + 1], mag) &&
                 same_value(out[i].z, oz[i + 1], mag);
        }
        CHECK(ok);
        // In place.
        std::vector<T> px(x), py(y), pz(z);
        rotate(qv, px.data() + 1, py.data() + 1, pz.data() + 1, px.data() + 1, py.data() + 1, pz.data() + 1, n);
        CHECK(check(px, py, pz));
    }
}
