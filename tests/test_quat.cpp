// SPDX-License-Identifier: MIT
// quat.hpp: the type, its layout, the algebra of sections 7 and 8, range safety and degenerate input.
// Three kinds of check: the document's worked examples, identities on seeded random inputs, and a
// long double reference (tests/support/support.hpp, namespace reference).
#include "support/support.hpp"

#include <cstddef>
#include <cstring>
#include <type_traits>

using namespace hamilton;
using namespace hamilton::literals;
using namespace hamilton::test;
namespace ref_ = hamilton::test::reference;

namespace {
constexpr int n_random = 4000;
}  // namespace

// ---------------------------------------------------------------------------------------------
// The type

TEST_CASE("quatf is 16 bytes, standard layout, trivially copyable, stored x y z w", "[quat][layout]") {
    STATIC_REQUIRE(sizeof(quatf) == 16);
    STATIC_REQUIRE(sizeof(quatd) == 32);
    STATIC_REQUIRE(alignof(quatf) == alignof(float));
    STATIC_REQUIRE(std::is_standard_layout_v<quatf>);
    STATIC_REQUIRE(std::is_trivially_copyable_v<quatf>);
    STATIC_REQUIRE(std::is_trivially_copyable_v<quatd>);
    STATIC_REQUIRE(std::is_trivially_copyable_v<quatl>);
    STATIC_REQUIRE(offsetof(quatf, x) == 0);
    STATIC_REQUIRE(offsetof(quatf, y) == 4);
    STATIC_REQUIRE(offsetof(quatf, z) == 8);
    STATIC_REQUIRE(offsetof(quatf, w) == 12);
    STATIC_REQUIRE(sizeof(vec3f) == 12);
    STATIC_REQUIRE(std::is_trivially_copyable_v<vec3f>);
    STATIC_REQUIRE(sizeof(glm::quat) == sizeof(quatf));
}

TEMPLATE_TEST_CASE("arrays of quat copy to and from glm::qua arrays as raw bytes", "[quat][layout][glm]",
                   HAMILTON_REAL_TYPES) {
    using T = TestType;
    using G = glm::qua<T, glm::defaultp>;
    rng g(1);
    constexpr int n = 64;
    quat<T> ours[n];
    for (auto& q : ours) q = random_quat<T>(g);
    G theirs[n];
    std::memcpy(theirs, ours, sizeof ours);
    quat<T> back[n];
    std::memcpy(back, theirs, sizeof theirs);
    for (int i = 0; i < n; ++i) {
        // GLM's named fields hold our named fields: the bytes agree on the order x, y, z, w.
        CHECK(theirs[i].x == ours[i].x);
        CHECK(theirs[i].y == ours[i].y);
        CHECK(theirs[i].z == ours[i].z);
        CHECK(theirs[i].w == ours[i].w);
        CHECK(back[i] == ours[i]);
        // And the algebra agrees on the copied values: GLM's product of the copies is ours.
        if (i > 0) CHECK(error_ulps(from_glm(theirs[i - 1] * theirs[i]), ours[i - 1] * ours[i]) <= ulps::arithmetic);
    }
}

TEMPLATE_TEST_CASE("construction: brace order is storage order, default is the identity", "[quat]",
                   HAMILTON_ALL_REAL_TYPES) {
    using T = TestType;
    using Q = quat<T>;
    constexpr Q q{1, 2, 3, 4};  // 4 + 1i + 2j + 3k
    STATIC_REQUIRE(q.x == 1);
    STATIC_REQUIRE(q.y == 2);
    STATIC_REQUIRE(q.z == 3);
    STATIC_REQUIRE(q.w == 4);
    STATIC_REQUIRE(real_part(q) == 4);
    STATIC_REQUIRE(vector_part(q) == vec3<T>{1, 2, 3});
    STATIC_REQUIRE(Q{} == Q{0, 0, 0, 1});
    STATIC_REQUIRE(Q::real(5) == Q{0, 0, 0, 5});
    STATIC_REQUIRE(Q::pure({1, 2, 3}) == Q{1, 2, 3, 0});
    STATIC_REQUIRE(Q(vec3<T>{1, 2, 3}, 4) == q);
    // Conversion between precisions.
    CHECK(quatf(quatd{0.5, 0.25, -2, 8}) == quatf{0.5f, 0.25f, -2, 8});
    CHECK(quatd(quatf{0.1f, 0, 0, 0}).x == static_cast<double>(0.1f));
}

TEMPLATE_TEST_CASE("from_wxyz takes w first, like GLM's constructor, and stores x y z w", "[quat][glm]",
                   HAMILTON_REAL_TYPES) {
    using T = TestType;
    using G = glm::qua<T, glm::defaultp>;
    // The literal port of glm::quat(1, 0, 0, 0) is the identity through from_wxyz, i through braces.
    CHECK(from_wxyz<T>(1, 0, 0, 0) == quat<T>{});
    CHECK(from_glm(G(T(1), T(0), T(0), T(0))) == from_wxyz<T>(1, 0, 0, 0));
    CHECK(quat<T>{1, 0, 0, 0} == quat<T>(1_i));
    // Every component lands in its named field: compared with GLM's w-first constructor, field by field.
    rng g(13);
    for (int n = 0; n < 100; ++n) {
        const quat<T> r = random_quat<T>(g);
        const quat<T> q = from_wxyz(r.w, r.x, r.y, r.z);
        const G h(r.w, r.x, r.y, r.z);
        CHECK(q == r);
        CHECK(q.x == h.x);
        CHECK(q.y == h.y);
        CHECK(q.z == h.z);
        CHECK(q.w == h.w);
    }
    // T is deduced from w alone; the other arguments convert.
    STATIC_REQUIRE(std::is_same_v<decltype(from_wxyz(T(1), 0, 0, 0)), quat<T>>);
    STATIC_REQUIRE(noexcept(from_wxyz(T(1), T(2), T(3), T(4))));
}

TEMPLATE_TEST_CASE("== is exact: -0 == 0, NaN != NaN, q != -q", "[quat]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    using Q = quat<T>;
    CHECK(Q{-T(0), 0, 0, 1} == Q{0, 0, 0, 1});
    CHECK(Q{nan_v<T>, 0, 0, 1} != Q{nan_v<T>, 0, 0, 1});
    const Q q{1, 2, 3, 4};
    CHECK(q != -q);
    CHECK_FALSE(q != q);
    CHECK(q != Q{1, 2, 3, std::nextafter(T(4), T(5))});
}

// ---------------------------------------------------------------------------------------------
// The document's worked examples (sections 7 and 8)

TEMPLATE_TEST_CASE("section 8: the six unit products and the axiom i^2 = j^2 = k^2 = ijk = -1", "[quat][document]",
                   HAMILTON_ALL_REAL_TYPES) {
    using Q = quat<TestType>;
    const Q one{}, i{1, 0, 0, 0}, j{0, 1, 0, 0}, k{0, 0, 1, 0};
    CHECK(i * j == k);
    CHECK(j * i == -k);
    CHECK(j * k == i);
    CHECK(k * j == -i);
    CHECK(k * i == j);
    CHECK(i * k == -j);
    CHECK(i * i == -one);
    CHECK(j * j == -one);
    CHECK(k * k == -one);
    CHECK(i * j * k == -one);
    // Real numbers commute with everything: 2(3i + j) = (3i + j)2 = 6i + 2j.
    CHECK(2 * (3 * i + j) == (3 * i + j) * 2);
    CHECK(2 * (3 * i + j) == 6 * i + 2 * j);
}

TEST_CASE("section 8: (1 - i + 2j)(j - k) = -2 - 2i - 2k, written with literals", "[quat][document][literals]") {
    CHECK((1 - 1_i + 2_j) * (1_j - 1_k) == -2 - 2_i - 2_k);
    // The same in float, through the precision conversion.
    CHECK(quatf(1 - 1_i + 2_j) * quatf(1_j - 1_k) == quatf(-2 - 2_i - 2_k));
    // Floating literals, and the section 7 example 1 + 2.5i − 5.71j.
    const quatd q = 1 + 2.5_i - 5.71_j;
    CHECK(q == quatd{2.5, -5.71, 0, 1});
    CHECK(0.5_k == quatd{0, 0, 0.5, 0});
    CHECK(1_i == quatd{1, 0, 0, 0});
}

TEMPLATE_TEST_CASE("section 7: the product formula, against the document's formula in long double",
                   "[quat][document][random]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(7);
    worst_error w;
    for (int n = 0; n < n_random; ++n) {
        const quat<T> p = random_general<T>(g, 3), q = random_general<T>(g, 3);
        w.add(error_ulps(p * q, ref_::mul(ref(p), ref(q))), p);
    }
    INFO("worst input " << w.input);
    CHECK(w.ulps <= ulps::arithmetic);
}

namespace {
// The product's two documented summation orders (quat.hpp, detail::product_pairwise), a rounding a
// statement. g++ contracts across statements, so the bit checks that use it run only where nothing
// contracts (the test's `exact`).
template <class T>
quat<T> product_in_order(const quat<T>& p, const quat<T>& q, bool pairwise) {
    const T t[4][4] = {{p.w * q.x, p.x * q.w, p.y * q.z, p.z * q.y},
                       {p.w * q.y, p.y * q.w, p.z * q.x, p.x * q.z},
                       {p.w * q.z, p.z * q.w, p.x * q.y, p.y * q.x},
                       {p.w * q.w, -(p.x * q.x), -(p.y * q.y), p.z * q.z}};
    T r[4];
    for (int c = 0; c < 4; ++c) {
        if (pairwise) {
            const T lo = t[c][0] + t[c][1];
            const T hi = t[c][2] - t[c][3];
            r[c] = lo + hi;
        } else {
            const T s1 = t[c][0] + t[c][1];
            const T s2 = s1 + t[c][2];
            r[c] = s2 - t[c][3];
        }
    }
    return {r[0], r[1], r[2], r[3]};
}
template <class T>
constexpr quat<T> fixed_factor(int i) {
    const T c[6][4] = {{T(0.1), T(-1.7), T(3.3), T(0.25)},     {T(-2.9), T(0.013), T(1.1), T(-0.7)},
                       {T(1e-3), T(5.5), T(-0.31), T(2.2)},     {T(0.6), T(0.8), T(-0.0), T(1e4)},
                       {T(-7.25), T(3.1e-5), T(0.9), T(-0.45)}, {T(1.3), T(-1.9), T(2.7), T(-3.1)}};
    return {c[i][0], c[i][1], c[i][2], c[i][3]};
}
template <class T>
struct fixed_products {
    quat<T> r[36];
};
template <class T>
constexpr fixed_products<T> fixed_products_table() {
    fixed_products<T> t{};
    for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j) t.r[6 * i + j] = fixed_factor<T>(i) * fixed_factor<T>(j);
    return t;
}
}  // namespace

TEMPLATE_TEST_CASE("the product sums in its documented order, at run time as in constant evaluation",
                   "[quat][random]", HAMILTON_ALL_REAL_TYPES) {
    using T = TestType;
    // Pairwise for float under clang (in SSE lanes at run time), left to right elsewhere. Where the
    // compiler may contract or reassociate, the bits are not the formula's; the bound still holds.
    const bool pairwise = detail::product_pairwise<T>;
    const bool exact = !target_may_contract && !HAMILTON_TEST_FAST_MATH;
    rng g(71);
    int same = 0, orders_differ = 0;
    for (int n = 0; n < n_random; ++n) {
        const quat<T> p = random_general<T>(g, 3), q = random_general<T>(g, 3);
        const quat<T> want = product_in_order(p, q, pairwise);
        same += same_bits(p * q, want) ? 1 : 0;
        orders_differ += same_bits(product_in_order(p, q, true), product_in_order(p, q, false)) ? 0 : 1;
        CHECK(error_ulps(p * q, ref_::mul(ref(p), ref(q))) <= ulps::arithmetic);
    }
    // The two orders round differently on these inputs, so the bit check tells them apart (where
    // it runs: fast math reassociates both into one).
    if (exact) {
        CHECK(orders_differ > n_random / 10);
        CHECK(same == n_random);
    }
    // Constant evaluation runs the scalar form: the same bits as the run-time (vector) form.
    constexpr fixed_products<T> table = fixed_products_table<T>();
    quat<T> f[6];
    for (int i = 0; i < 6; ++i) f[i] = fixed_factor<T>(i);
    volatile int one = 1;  // the run-time products are computed at run time
    for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j) {
            const quat<T> r = f[i * one] * f[j * one];
            INFO("factors " << i << ", " << j);
            if (exact) CHECK(same_bits(r, table.r[6 * i + j]));
            CHECK(error_ulps(r, ref_::mul(ref(f[i]), ref(f[j]))) <= ulps::arithmetic);
        }
}

TEMPLATE_TEST_CASE("section 8: q conj(q) = conj(q) q = |q|^2, and the inverse formula q^-1 = conj(q) / |q|^2",
                   "[quat][document][random]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(8);
    worst_error w_norm, w_inv, w_one;
    for (int n = 0; n < n_random; ++n) {
        const quat<T> q = random_general<T>(g, 3);
        const auto n2 = quat<long double>::real(ref_::norm2(ref(q)));
        w_norm.add(error_ulps(q * conjugate(q), n2), q);
        w_norm.add(error_ulps(conjugate(q) * q, n2), q);
        w_norm.add(error_ulps(length_squared(q), n2.w), q);
        w_inv.add(error_ulps(inverse(q), ref_::inv(ref(q))), q);
        w_one.add(error_ulps(q * inverse(q), quat<long double>{}), q);
        w_one.add(error_ulps(inverse(q) * q, quat<long double>{}), q);
    }
    INFO("worst q q̄ " << w_norm.input << ", worst inverse " << w_inv.input << ", worst q q⁻¹ " << w_one.input);
    CHECK(w_norm.ulps <= ulps::arithmetic);
    CHECK(w_inv.ulps <= ulps::division);
    CHECK(w_one.ulps <= ulps::division);
    // Exact small cases.
    CHECK(conjugate(quat<T>{1, 2, 3, 4}) == quat<T>{-1, -2, -3, 4});
    CHECK(length_squared(quat<T>{1, 2, 3, 4}) == 30);
    CHECK_THAT((inverse(quat<T>{0, 0, 0, 2})), is_exactly(quat<T>{0, 0, 0, T(0.5)}));
    CHECK_THAT((inverse(quat<T>{0, 4, 0, 0})), is_exactly(quat<T>{0, T(-0.25), 0, 0}));
}

TEMPLATE_TEST_CASE("section 8: left division a^-1b and right division ab^-1 differ, a / b is right division",
                   "[quat][document][random]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    using Q = quat<T>;
    // a = 1 + i: a⁻¹ j = (j − k)/2 but j a⁻¹ = (j + k)/2.
    const Q a{1, 0, 0, 1}, j{0, 1, 0, 0};
    CHECK_THAT(left_divide(a, j), is_exactly(Q{0, T(0.5), T(-0.5), 0}));
    CHECK_THAT(right_divide(j, a), is_exactly(Q{0, T(0.5), T(0.5), 0}));
    CHECK(j / a == right_divide(j, a));
    rng g(9);
    worst_error wl, wr;
    int differ = 0;
    for (int n = 0; n < n_random; ++n) {
        const Q p = random_general<T>(g, 3), q = random_general<T>(g, 3);
        wl.add(error_ulps(left_divide(p, q), ref_::mul(ref_::inv(ref(p)), ref(q))), p);
        wr.add(error_ulps(right_divide(p, q), ref_::mul(ref(p), ref_::inv(ref(q)))), p);
        CHECK((p / q) == right_divide(p, q));
        // p⁻¹q and q p⁻¹ (the "same fraction" from the two sides) differ unless p and q commute.
        differ += left_divide(p, q) != right_divide(q, p);
    }
    INFO("worst left " << wl.input << ", worst right " << wr.input);
    CHECK(wl.ulps <= ulps::division);
    CHECK(wr.ulps <= ulps::division);
    CHECK(differ == n_random);
}

// ---------------------------------------------------------------------------------------------
// Identities on seeded random inputs, each side against the long double reference

TEMPLATE_TEST_CASE("+ and - (unary and binary) are exact to one rounding", "[quat][random]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(10);
    worst_error w;
    for (int n = 0; n < n_random; ++n) {
        const quat<T> p = random_general<T>(g, 3), q = random_general<T>(g, 3);
        const auto P = ref(p), Q = ref(q);
        const long double scale = ref_::abs(P) + ref_::abs(Q);  // a sum's rounding scales with its terms
        w.add(error_ulps_of(p + q, P + Q, scale), p);
        w.add(error_ulps_of(p - q, P - Q, scale), p);
        CHECK(-p == quat<T>{-p.x, -p.y, -p.z, -p.w});
        CHECK(+p == p);
        CHECK(p - q == p + (-q));
        CHECK(p + q == q + p);
    }
    INFO("worst " << w.input);
    CHECK(w.ulps <= ulps::arithmetic);
}

TEMPLATE_TEST_CASE("associativity (pq)r = p(qr)", "[quat][identity][random]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(11);
    worst_error w;
    for (int n = 0; n < n_random; ++n) {
        const quat<T> p = random_general<T>(g, 2), q = random_general<T>(g, 2), r = random_general<T>(g, 2);
        const auto want = ref_::mul(ref_::mul(ref(p), ref(q)), ref(r));
        w.add(error_ulps((p * q) * r, want), p);
        w.add(error_ulps(p * (q * r), want), p);
    }
    INFO("worst " << w.input);
    CHECK(w.ulps <= ulps::chained);
}

TEMPLATE_TEST_CASE("distributivity p(q + r) = pq + pr and (q + r)p = qp + rp", "[quat][identity][random]",
                   HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(12);
    worst_error w;
    for (int n = 0; n < n_random; ++n) {
        const quat<T> p = random_general<T>(g, 2), q = random_general<T>(g, 2), r = random_general<T>(g, 2);
        const auto P = ref(p), Q = ref(q), R = ref(r);
        const auto left = ref_::mul(P, Q + R), right = ref_::mul(Q + R, P);
        const long double scale = ref_::abs(P) * (ref_::abs(Q) + ref_::abs(R));
        w.add(error_ulps_of(p * (q + r), left, scale), p);
        w.add(error_ulps_of(p * q + p * r, left, scale), p);
        w.add(error_ulps_of((q + r) * p, right, scale), p);
        w.add(error_ulps_of(q * p + r * p, right, scale), p);
    }
    INFO("worst " << w.input);
    CHECK(w.ulps <= ulps::chained);
}

TEMPLATE_TEST_CASE("non-commutativity: pq - qp = 2 (v_p x v_q), and real scalars commute", "[quat][identity][random]",
                   HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(13);
    worst_error w;
    int differ = 0;
    for (int n = 0; n < n_random; ++n) {
        const quat<T> p = random_general<T>(g, 2), q = random_general<T>(g, 2);
        const T s = uniform<T>(g, -10, 10);
        const auto P = ref(p), Q = ref(q);
        const auto c = cross(vector_part(P), vector_part(Q));
        const quat<long double> want{2 * c.x, 2 * c.y, 2 * c.z, 0};
        w.add(error_ulps_of(p * q - q * p, want, ref_::abs(P) * ref_::abs(Q)), p);
        differ += p * q != q * p;
        CHECK(s * p == p * s);
        CHECK(quat<T>::real(s) * p == p * quat<T>::real(s));
    }
    INFO("worst " << w.input);
    CHECK(w.ulps <= ulps::chained);
    CHECK(differ == n_random);
}

TEMPLATE_TEST_CASE("|pq| = |p||q|, (pq)^-1 = q^-1p^-1, conj(pq) = conj(q)conj(p)", "[quat][identity][random]",
                   HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(14);
    worst_error w_len, w_inv, w_conj;
    for (int n = 0; n < n_random; ++n) {
        const quat<T> p = random_general<T>(g, 3), q = random_general<T>(g, 3);
        const auto P = ref(p), Q = ref(q);
        w_len.add(error_ulps(length(p * q), ref_::abs(P) * ref_::abs(Q)), p);
        w_len.add(error_ulps(length(p) * length(q), ref_::abs(P) * ref_::abs(Q)), p);
        const auto inv_pq = ref_::inv(ref_::mul(P, Q));
        w_inv.add(error_ulps(inverse(p * q), inv_pq), p);
        w_inv.add(error_ulps(inverse(q) * inverse(p), inv_pq), p);
        const auto conj_pq = conjugate(ref_::mul(P, Q));
        w_conj.add(error_ulps(conjugate(p * q), conj_pq), p);
        w_conj.add(error_ulps(conjugate(q) * conjugate(p), conj_pq), p);
    }
    INFO("worst |pq| " << w_len.input << ", worst (pq)⁻¹ " << w_inv.input << ", worst conj " << w_conj.input);
    CHECK(w_len.ulps <= ulps::arithmetic);
    CHECK(w_inv.ulps <= ulps::division);
    CHECK(w_conj.ulps <= ulps::arithmetic);
}

TEMPLATE_TEST_CASE("dot is the 4-D dot product, conjugate negates the vector part", "[quat][random]",
                   HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(15);
    worst_error w;
    for (int n = 0; n < n_random; ++n) {
        const quat<T> p = random_general<T>(g, 3), q = random_general<T>(g, 3);
        const auto P = ref(p), Q = ref(q);
        const long double want = P.w * Q.w + P.x * Q.x + P.y * Q.y + P.z * Q.z;
        // The sum can cancel: its rounding is set by |p||q|.
        w.add(error_ulps_of(quat<T>::real(dot(p, q)), quat<long double>::real(want), ref_::abs(P) * ref_::abs(Q)), p);
        CHECK(dot(p, q) == dot(q, p));
        CHECK(conjugate(p) == quat<T>{-p.x, -p.y, -p.z, p.w});
        CHECK(conjugate(conjugate(p)) == p);
    }
    INFO("worst " << w.input);
    CHECK(w.ulps <= ulps::arithmetic);
}

TEMPLATE_TEST_CASE("compound assignment agrees with the binary operators", "[quat][random]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(16);
    for (int n = 0; n < 200; ++n) {
        const quat<T> p = random_general<T>(g, 2), q = random_general<T>(g, 2);
        const T s = uniform<T>(g, T(0.5), T(2));
        quat<T> a = p;
        a += q;
        CHECK(a == p + q);
        a = p;
        a -= q;
        CHECK(a == p - q);
        a = p;
        a *= q;
        if (HAMILTON_TEST_FMA || HAMILTON_TEST_FAST_MATH) {
            // FMA and fast-math builds: the four-term sums of a *= q and p * q are contracted into
            // different fused operations in each context (clang -ffp-contract=fast): a product's
            // rounding, not bit for bit.
            CHECK(error_ulps_of(a, ref(p * q), length(ref(p)) * length(ref(q))) <= ulps::arithmetic);
        } else {
            CHECK(a == p * q);
        }
        a = p;
        a /= q;
        if (HAMILTON_TEST_FMA || HAMILTON_TEST_FAST_MATH) {
            // FMA and fast-math builds: a /= q and p / q are inlined into different contexts and
            // contracted (or reassociated) differently, so they agree to the rounding of a
            // division, not bit for bit.
            CHECK(error_ulps(a, ref(p / q)) <= ulps::division);
        } else {
            CHECK(a == p / q);
        }
        a = p;
        a *= s;
        CHECK(a == p * s);
        a = p;
        a /= s;
        CHECK(a == p / s);
    }
}

// ---------------------------------------------------------------------------------------------
// Scalars of any arithmetic type on either side

TEMPLATE_TEST_CASE("scalars mix with quaternions on both sides of + - * / (int, float, double)", "[quat][scalar]",
                   HAMILTON_REAL_TYPES) {
    using T = TestType;
    using Q = quat<T>;
    const Q q{1, -2, T(0.5), 4};
    auto check_scalar = [&q](auto s) {
        const T t = static_cast<T>(s);
        CHECK(q + s == q + Q::real(t));
        CHECK(s + q == Q::real(t) + q);
        CHECK(q - s == q - Q::real(t));
        CHECK(s - q == Q::real(t) - q);
        CHECK(q * s == q * Q::real(t));
        CHECK(s * q == Q::real(t) * q);
        CHECK_THAT(q / s, is_exactly(Q{q.x / t, q.y / t, q.z / t, q.w / t}));
        CHECK(s / q == Q::real(t) * inverse(q));
    };
    check_scalar(2);
    check_scalar(-3);
    check_scalar(2.5f);
    check_scalar(0.25);
    check_scalar(static_cast<long long>(8));
    // The results keep the quaternion's type.
    STATIC_REQUIRE(std::is_same_v<decltype(q + 1), Q>);
    STATIC_REQUIRE(std::is_same_v<decltype(2.0 * q), Q>);
    STATIC_REQUIRE(std::is_same_v<decltype(1.0f / q), Q>);
    STATIC_REQUIRE(std::is_same_v<decltype(q - 1u), Q>);
    // Exact small cases.
    CHECK(1 + q == Q{1, -2, T(0.5), 5});
    CHECK(1 - q == Q{-1, 2, T(-0.5), -3});
    CHECK(2 * q == Q{2, -4, 1, 8});
    CHECK(q / 2 == Q{T(0.5), -1, T(0.25), 2});
    CHECK_THAT((2 / Q{0, 0, 0, 4}), is_exactly(Q{0, 0, 0, T(0.5)}));
}

// ---------------------------------------------------------------------------------------------
// length, normalize, inverse: no overflow or underflow anywhere in the type's range

TEST_CASE("length of (1e30, 1e30, 0, 0) in float is 1.414e30, not inf, tiny values are not 0", "[quat][range]") {
    // Inputs through opaque(): an overflow the compiler can see is poison under fast math.
    const quatf big{opaque(1e30f), opaque(1e30f), 0, 0};
    CHECK(error_ulps(length(big), std::sqrt(2.0L) * 1e30L) <= ulps::arithmetic);
    CHECK(hamilton::test::is_inf(length_squared(big)));  // documented: it may overflow
    const quatf tiny{0, 0, 0, opaque(1e-30f)};
    if (HAMILTON_TEST_FAST_MATH)  // clang's fast-math float sqrt goes through rsqrt: within an ulp
        CHECK(error_ulps(length(tiny), static_cast<long double>(1e-30f)) <= 1);
    else
        CHECK(length(tiny) == 1e-30f);
    CHECK_THAT(normalize(tiny), is_exactly(quatf{0, 0, 0, 1}));
    CHECK_THAT((normalize(quatf{0, 1e-30f, 0, 0})), is_exactly(quatf{0, 1, 0, 0}));
    CHECK(error_ulps(normalize(big), quat<long double>{std::sqrt(0.5L), std::sqrt(0.5L), 0, 0}) <= ulps::division);
    CHECK(error_ulps(inverse(quatf{1e20f, 0, 0, 0}), quat<long double>{-1e-20L, 0, 0, 0}) <= ulps::division);
    CHECK(error_ulps(inverse(quatf{1e-25f, 0, 0, 0}), quat<long double>{-1e25L, 0, 0, 0}) <= ulps::division);
}

TEMPLATE_TEST_CASE("length, normalize, inverse at the extremes: max finite and denormals", "[quat][range]",
                   HAMILTON_ALL_REAL_TYPES) {
    using T = TestType;
    using Q = quat<T>;
    const T max = std::numeric_limits<T>::max(), dmin = std::numeric_limits<T>::denorm_min();
    const T nmin = std::numeric_limits<T>::min();
    // Max finite.
    CHECK_THAT(length(Q{max, 0, 0, 0}), is_exactly(max));
    CHECK_THAT(length(Q{max / 2, max / 2, max / 2, max / 2}), is_exactly(max));
    // √2 max is not finite: overflow is the right answer (+inf read from the bits: fast math folds == inf).
    CHECK(hamilton::test::is_inf(length(Q{max, max, 0, 0})));
    CHECK(length(Q{max, max, 0, 0}) > 0);
    CHECK_THAT((normalize(Q{max, max, max, max})), is_exactly(Q{T(0.5), T(0.5), T(0.5), T(0.5)}));
    CHECK_THAT((normalize(Q{0, 0, -max, 0})), is_exactly(Q{0, 0, -1, 0}));
    // 1/max is below the smallest normal: one rounding into the denormals.
    const Q inv_max = inverse(Q{max, 0, 0, 0});
    CHECK(std::fabs(inv_max.x + T(1) / max) <= dmin);
    CHECK(inv_max.y == 0);
    CHECK(inv_max.w == 0);
    // Denormals: exact lengths, exact directions.
    CHECK(length(Q{dmin, 0, 0, 0}) == dmin);
    CHECK(length(Q{3 * dmin, 4 * dmin, 0, 0}) == 5 * dmin);
    CHECK(length(Q{0, 0, 3 * nmin, 4 * nmin}) == 5 * nmin);
    // Under fast math on SSE, denormals-are-zero reads these inputs as the zero quaternion: the
    // documented zero answers (identity, nullopt) instead.
    if (daz_v<T>) {
        CHECK(normalize(Q{dmin, 0, 0, 0}) == Q{});
        CHECK(normalize(Q{3 * dmin, 0, 4 * dmin, 0}) == Q{});
        CHECK_FALSE(try_normalize(Q{0, dmin, 0, 0}).has_value());
    } else {
        CHECK(normalize(Q{dmin, 0, 0, 0}) == Q{1, 0, 0, 0});
        CHECK(normalize(Q{0, 0, 0, -dmin}) == Q{0, 0, 0, -1});
        CHECK(normalize(Q{3 * dmin, 0, 4 * dmin, 0}) == Q{T(3) / T(5), 0, T(4) / T(5), 0});
        CHECK(try_normalize(Q{0, dmin, 0, 0}).has_value());
    }
    // 1/denormal overflows (the true value exceeds max); 1/(smallest normal) does not.
    const Q inv_dmin = inverse(Q{0, 0, 0, dmin});
    if (daz_v<T> && hamilton::test::is_nan(inv_dmin.w)) {  // DAZ read dmin as 0: the zero input's NaN
        CHECK(hamilton::test::is_nan(inv_dmin.x));
    } else {
        CHECK(hamilton::test::is_inf(inv_dmin.w));
        CHECK(inv_dmin.w > 0);
    }
    CHECK_THAT((inverse(Q{0, 0, 0, nmin})), is_exactly(Q{0, 0, 0, T(1) / nmin}));
    CHECK_THAT((inverse(Q{0, 4 * nmin, 0, 0})), is_exactly(Q{0, T(-0.25) / nmin, 0, 0}));
}

TEMPLATE_TEST_CASE("length, normalize, inverse against the reference over the whole exponent range",
                   "[quat][range][random]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(17);
    // Magnitudes 10^-e .. 10^e with the results still normal: e = 30 for float, 300 for double.
    const int e = std::numeric_limits<T>::max_exponent10 - 8;
    worst_error w_len, w_norm, w_inv;
    for (int n = 0; n < n_random; ++n) {
        const quat<T> q = random_general<T>(g, e);
        const auto Q = ref(q);
        w_len.add(error_ulps(length(q), ref_::abs(Q)), q);
        const long double a = ref_::abs(Q);
        w_norm.add(error_ulps(normalize(q), quat<long double>{Q.x / a, Q.y / a, Q.z / a, Q.w / a}), q);
        w_norm.add(error_ulps(*try_normalize(q), quat<long double>{Q.x / a, Q.y / a, Q.z / a, Q.w / a}), q);
        w_inv.add(error_ulps(inverse(q), ref_::inv(Q)), q);
        w_inv.add(error_ulps(*try_inverse(q), ref_::inv(Q)), q);
    }
    INFO("worst length " << w_len.input << ", worst normalize " << w_norm.input << ", worst inverse " << w_inv.input);
    CHECK(w_len.ulps <= ulps::arithmetic);
    CHECK(w_norm.ulps <= ulps::division);
    CHECK(w_inv.ulps <= ulps::division);
}

// ---------------------------------------------------------------------------------------------
// Degenerate input: a documented answer, never undefined behaviour

TEMPLATE_TEST_CASE("zero: normalize gives the identity, inverse and division give NaN, try_ gives nullopt",
                   "[quat][degenerate]", HAMILTON_ALL_REAL_TYPES) {
    using T = TestType;
    using Q = quat<T>;
    const Q zero{0, 0, 0, 0}, q{1, 2, 3, 4};
    CHECK(normalize(zero) == Q{});
    CHECK(normalize(Q{-T(0), 0, -T(0), 0}) == Q{});
    CHECK_FALSE(try_normalize(zero).has_value());
    CHECK(all_nan(inverse(zero)));
    CHECK_FALSE(try_inverse(zero).has_value());
    CHECK(all_nan(q / zero));
    CHECK(all_nan(right_divide(q, zero)));
    CHECK(all_nan(left_divide(zero, q)));
    CHECK(all_nan(q / T(0)));
    CHECK(all_nan(q / 0));
    CHECK(all_nan(2 / zero));
    CHECK(length(zero) == 0);
    // Dividing zero by something is fine.
    CHECK(zero / q == Q{0, 0, 0, 0});
}

TEMPLATE_TEST_CASE("NaN in, NaN out", "[quat][degenerate]", HAMILTON_ALL_REAL_TYPES) {
    using T = TestType;
    using Q = quat<T>;
    const T nan = nan_v<T>;
    for (const Q q : {Q{nan, 0, 0, 0}, Q{0, nan, 0, 1}, Q{0, 0, nan, 0}, Q{1, 2, 3, nan}, Q{inf_v<T>, nan, 0, 0}}) {
        CAPTURE(q);
        CHECK(hamilton::test::is_nan(length(q)));
        CHECK(all_nan(normalize(q)));
        CHECK_FALSE(try_normalize(q).has_value());
        CHECK(all_nan(inverse(q)));
        CHECK_FALSE(try_inverse(q).has_value());
        CHECK(all_nan(Q{1, 2, 3, 4} / q));
        CHECK(detail::has_nan(q * Q{1, 2, 3, 4}));
        CHECK(detail::has_nan(q + Q{1, 2, 3, 4}));
        CHECK(q != q);
    }
}

TEMPLATE_TEST_CASE("infinite components: length +inf, normalize to their direction, inverse 0",
                   "[quat][degenerate]", HAMILTON_ALL_REAL_TYPES) {
    using T = TestType;
    using Q = quat<T>;
    const T inf = inf_v<T>;
    CHECK(hamilton::test::is_inf(length(Q{inf, 1, 0, 0})));  // +inf: infinite and positive
    CHECK(length(Q{inf, 1, 0, 0}) > 0);
    CHECK(hamilton::test::is_inf(length(Q{0, 0, 0, -inf})));
    CHECK(length(Q{0, 0, 0, -inf}) > 0);
    CHECK_THAT((normalize(Q{inf, 1, 0, 0})), is_exactly(Q{1, 0, 0, 0}));
    CHECK_THAT((normalize(Q{0, 0, -inf, 5})), is_exactly(Q{0, 0, -1, 0}));
    const Q two_inf = normalize(Q{inf, -inf, 0, 1});
    CHECK(error_ulps(two_inf, quat<long double>{std::sqrt(0.5L), -std::sqrt(0.5L), 0, 0}) <= ulps::division);
    CHECK_THAT((*try_normalize(Q{0, inf, 0, 0})), is_exactly(Q{0, 1, 0, 0}));
    CHECK(inverse(Q{inf, 1, 2, 3}) == Q{0, 0, 0, 0});
    CHECK(*try_inverse(Q{0, 0, 0, -inf}) == Q{0, 0, 0, 0});
}

TEST_CASE("vec3: length and normalize are range-safe too", "[vec3][range]") {
    CHECK(error_ulps(length(vec3f{1e30f, 1e30f, 0}), std::sqrt(2.0L) * 1e30L) <= ulps::arithmetic);
    CHECK(length(vec3f{0, 3e-30f, 4e-30f}) == 5e-30f);
    CHECK_THAT(normalize(vec3f{0, 0, 1e-30f}), is_exactly(vec3f{0, 0, 1}));
    CHECK(normalize(vec3d{0, 0, 0}) == vec3d{0, 0, 0});
    CHECK(normalize(vec3d{std::numeric_limits<double>::infinity(), 0, 0}) == vec3d{1, 0, 0});
    CHECK(hamilton::test::is_nan(length(vec3d{std::nan(""), 1, 0})));
    CHECK(cross(vec3d{1, 0, 0}, vec3d{0, 1, 0}) == vec3d{0, 0, 1});
    CHECK(dot(vec3d{1, 2, 3}, vec3d{4, -5, 6}) == 12);
}
